#pragma once
// s* of a target given as a probe pose: the features of the exact, noise-free section at that pose
// (no normals needed), exactly as the simulated loop captures its targets (components/sim).
#include <Eigen/Core>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/phantom/phantom.hpp"

#include <string>
#include <vector>

namespace sonoservo::control {

struct CapturedTarget {
  Eigen::VectorXd s_star;
  std::vector<Contour> sections;  ///< the exact sections used, largest first, with exact normals
};

/// s* from the first `features.sections()` of `sections` (largest first), from the points only:
/// normals do not change s. `source` names where they came from in the error ("the target pose",
/// "the target image"). Throws std::runtime_error when there are too few sections or a feature is
/// undefined.
CapturedTarget targetFromSections(std::vector<Contour> sections, const FeatureSet& features, const std::string& source);

/// Throws std::runtime_error when the pose shows fewer sections than the feature set stacks, or
/// a feature is undefined there.
CapturedTarget captureTarget(const phantom::Phantom& phantom, const Pose& world_T_probe, const FeatureSet& features,
                             int contour_points);

}  // namespace sonoservo::control

namespace sonoservo::sim {
struct Scenario;
class SectionSensor;
}  // namespace sonoservo::sim

namespace sonoservo::control {

/// s* of scenario target `index` exactly as the simulated loop captures it: with `capture: exact`
/// the exact section (above); with `capture: image` the sections `sensor` segments from the image
/// acquired at the target pose (the thesis's desired image; sensor = the scenario's SectionSensor,
/// sim::makeDefaultPerception). Throws std::runtime_error naming the target.
CapturedTarget captureScenarioTarget(const sim::Scenario& scenario, int index, sim::SectionSensor* sensor);

}  // namespace sonoservo::control
