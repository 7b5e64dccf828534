#pragma once
// s* of a target given as a probe pose: the features of the exact, noise-free section at that pose
// (no normals needed), or of sections segmented from the image acquired there. The simulated loop,
// the servo and the mission capture their targets with these.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::pipeline {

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

}  // namespace sonoservo::pipeline
