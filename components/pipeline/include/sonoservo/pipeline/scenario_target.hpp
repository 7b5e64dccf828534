#pragma once
// s* of a scenario's target (`targets[k].pose`, `capture`), the one rule the simulated loop and the
// graph's mission share: with `capture: exact` the exact, noise-free section at the target pose;
// with `capture: image` the sections segmented from the image acquired there (the thesis's desired
// image). The exact s* is kept alongside when the phantom gives one.
#include <Eigen/Core>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/pipeline/target_capture.hpp"

namespace sonoservo::pipeline {

struct ScenarioTarget {
  CapturedTarget desired;        ///< what the servo goes to
  Eigen::VectorXd exact_s_star;  ///< s* of the exact section; empty when there is none (volume only)
};

/// The sections of the desired image at a target pose, given the target's seed point (or none).
using DesiredSections =
    std::function<std::vector<Contour>(const Pose& target_pose, const std::optional<Eigen::Vector2d>& seed_point)>;

/// Throws std::runtime_error naming why (too few sections, nothing segmented), config::ConfigError
/// for a seed point that cannot start a segmentation. `desired` is needed with `capture: image` only.
ScenarioTarget captureScenarioTarget(const config::Scenario& scenario, int index, const DesiredSections& desired);

/// The segmentation of a desired image (what `desired` does for a simulated probe): a fresh
/// segmenter, started at `seed_point`, else from the exact section at `pose`, else (a snake on a
/// volume) at the start image's seed; a snake is refined on the still image so that s* is its
/// converged answer. Sections by id. Throws config::ConfigError for a seed outside every section,
/// std::runtime_error when nothing is found.
std::vector<Contour> segmentDesiredImage(const config::Scenario& scenario, const cv::Mat& image,
                                         const ImageGeometry& geometry, const Pose& pose,
                                         const std::optional<Eigen::Vector2d>& seed_point);

}  // namespace sonoservo::pipeline
