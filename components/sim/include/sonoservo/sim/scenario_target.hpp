#pragma once
// s* of a scenario's target (`targets[k].pose`, `capture`), the one rule the simulated loop and the
// graph's mission share: with `capture: exact` the exact, noise-free section at the target pose;
// with `capture: image` the sections the scenario's sensor segments from the image acquired there
// (the thesis's desired image). The exact s* is kept alongside when the phantom gives one.
#include <Eigen/Core>

#include "sonoservo/pipeline/target_capture.hpp"

namespace sonoservo::sim {

struct Scenario;
class SectionSensor;

struct ScenarioTarget {
  pipeline::CapturedTarget desired;  ///< what the servo goes to
  Eigen::VectorXd exact_s_star;      ///< s* of the exact section; empty when there is none (volume only)
};

/// Throws std::runtime_error naming why (too few sections, nothing segmented), ConfigError for a
/// seed point that cannot start a segmentation. `sensor` is needed with `capture: image` only.
ScenarioTarget captureScenarioTarget(const Scenario& scenario, int index, SectionSensor* sensor);

}  // namespace sonoservo::sim
