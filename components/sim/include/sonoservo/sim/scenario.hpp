#pragma once
// A simulation scenario (the YAML format documented in docs/formats.md, "Scenario file").
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "sonoservo/core/control_law.hpp"
#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/phantom/phantom.hpp"
#include "sonoservo/sim/yaml_fields.hpp"

namespace sonoservo::sim {

struct TargetSpec {
  Pose pose;                ///< the desired features are those seen at this pose
  int hold_iterations = 0;  ///< frames to stay still after reaching it (estimators keep running)
  /// Imaging runs: probe-frame point (m) inside the section of the target image, where the
  /// segmentation of the desired image starts (the user's click); default: the exact section.
  std::optional<Eigen::Vector2d> seed_point;
};

struct ControlSettings {
  ControlLawParameters law;
  double period = 0.04;       ///< s, one frame (25 Hz)
  int max_iterations = 1000;  ///< per target
  double tolerance = 1e-6;    ///< on |s - s*|
  /// Keep servoing to max_iterations after reaching the tolerance (noise studies: the target
  /// counts as reached if |s - s*| is below tolerance at the end; `iterations` is the first
  /// frame it was).
  bool run_to_horizon = false;
};

struct NoiseSettings {
  double contour_std = 0.0;  ///< m, per coordinate, white Gaussian (SCENARIOS: sigma = "amplitude")
  unsigned long seed = 0;
};

struct ExcitationSettings {
  Twist velocity = Twist::Zero();  ///< body-frame, m/s and rad/s
  int iterations = 0;
};

struct Scenario {
  std::string name;
  phantom::Phantom phantom;
  Pose start_pose;
  std::vector<TargetSpec> targets;
  std::vector<std::string> feature_names;
  int sections = 1;  ///< sections stacked in the feature vector (METHOD 10.3)
  std::string normals = "model";
  YAML::Node estimator;  ///< raw `estimator:` map, validated by the estimator factory
  ExcitationSettings excitation;
  int contour_points = 400;
  ControlSettings control;
  NoiseSettings noise;
  std::string imaging = "contour";
  YAML::Node probe_image;  ///< raw `probe_image:` map (imaging: bmode | binary)
  /// Raw `volume:` map: a voxel volume as the image source instead of the phantom (imaging modes
  /// validate it). The phantom is then optional: when given it is the analytic truth.
  YAML::Node volume;
  std::string directory = ".";  ///< the scenario file's folder: relative volume paths start here
  /// Where s* comes from: "image" (segmented from the image acquired at the target pose, the
  /// default of imaging runs) or "exact" (the exact section, the default of `imaging: contour`).
  std::string capture = "exact";

  bool hasPhantom() const { return !phantom.empty(); }

  FeatureSet featureSet() const { return FeatureSet::fromNames(feature_names, sections); }
};

/// Parses and validates a scenario; throws ConfigError (or phantom::InvalidPhantom) naming the key.
Scenario scenarioFromYaml(const YAML::Node& root, const std::string& name = "scenario");
Scenario loadScenarioFile(const std::string& path);

/// The values `normals:` and `imaging:` accept in this build.
std::vector<std::string> supportedNormalSources();
std::vector<std::string> supportedImagingModes();

}  // namespace sonoservo::sim
