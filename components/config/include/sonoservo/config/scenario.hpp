#pragma once
// A scenario file (the YAML format of docs/formats.md, "Scenario file"), parsed once into typed
// settings: the world (simulation only), the servo, and the targets. No YAML node and no selector
// string survives the parser; every error is a ConfigError naming the key.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/config/config_error.hpp"
#include "sonoservo/config/servo_config.hpp"
#include "sonoservo/config/world_config.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::config {

struct TargetSpec {
  Pose pose;                ///< the desired features are those seen at this pose
  int hold_iterations = 0;  ///< frames to stay still after reaching it (estimators keep running)
  /// Imaging runs: probe-frame point (m) inside the section of the target image, where the
  /// segmentation of the desired image starts (the user's click); default: the exact section.
  std::optional<Eigen::Vector2d> seed_point;
};

struct Scenario {
  std::string name;             ///< the file's stem
  std::string directory = ".";  ///< the scenario file's folder (relative volume paths start here)
  WorldConfig world;
  ServoConfig servo;
  std::vector<TargetSpec> targets;
};

/// What the reader needs of the file. Whole: a simulation (`sonoservo sim`, the simulated devices,
/// the mission), the world is required. Servo: the graph's servo, estimation and segmentation,
/// which must also run beside real devices: the world's keys (phantom, volume, probe) may be
/// absent, and the rules that need the world (model normals, capture: exact) are left to the
/// component that uses it. Keys that are given are validated either way.
enum class ScenarioPart { Whole, Servo };

/// Parses and validates a scenario. `directory` resolves relative paths (volume files).
Scenario scenarioFromYaml(const YAML::Node& root, const std::string& name = "scenario",
                          const std::string& directory = ".", ScenarioPart part = ScenarioPart::Whole);
/// Reads and parses a scenario file; a missing file or invalid YAML is a ConfigError too.
Scenario loadScenarioFile(const std::string& path, ScenarioPart part = ScenarioPart::Whole);

/// The values `normals:` and `imaging:` accept.
std::vector<std::string> supportedNormalSources();
std::vector<std::string> supportedImagingModes();

}  // namespace sonoservo::config
