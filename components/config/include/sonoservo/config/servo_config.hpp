#pragma once
// What a scenario says about the servo: features, the control law and its limits, the normal
// source and its estimator, the open-loop excitation, how sections are segmented and where s*
// comes from. The simulated loop and the graph's servo, estimation and segmentation read it; it
// names no phantom and no image physics. Units: m, rad, s.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/core/control_law.hpp"
#include "sonoservo/core/motion_compensation.hpp"
#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/core/force_loop.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/estimation/model_free_normals.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/polar_snake.hpp"

namespace sonoservo::config {

/// Where the normals at the contour points come from (`normals:`): the model (METHOD 7) or one of
/// the model-free estimators (METHOD 9).
enum class NormalSource { Model, StraightLine, CurvedLine, Quadric, Kalman };

/// How sections are found in the image: none (exact contours are delivered), the polar snake of
/// B-mode images, or the threshold segmentation of binary images. Follows from `imaging:`.
enum class Segmentation { None, Snake, Threshold };

/// Where s* comes from (`capture:`): segmented from the image acquired at the target pose, or the
/// exact section there (needs the analytic phantom).
enum class Capture { Image, Exact };

struct ControlSettings {
  ControlLawParameters law;
  InteractionChoice interaction = InteractionChoice::Current;  ///< the L the law inverts
  double period = 0.04;                                        ///< s, one frame (25 Hz)
  int max_iterations = 1000;                                   ///< per target
  double tolerance = 1e-6;                                     ///< on |s - s*|
  /// Keep servoing to max_iterations after reaching the tolerance (noise studies: the target
  /// counts as reached if |s - s*| is below tolerance at the end; `iterations` is the first
  /// frame it was).
  bool run_to_horizon = false;
  /// No progress for this many servo frames (|s - s*| not below stall_ratio x its last progress
  /// mark) abandons the target with a fault (a fold); 0 disables; not with run_to_horizon.
  int stall_frames = 500;
  double stall_ratio = 0.9;
};

struct ExcitationSettings {
  Twist velocity = Twist::Zero();  ///< body-frame, m/s and rad/s
  int iterations = 0;
};

struct SegmentationSettings {
  Segmentation method = Segmentation::None;
  imaging::PolarSnakeOptions snake;  ///< `probe_image.harmonics`, output points
  imaging::BinarySegmentationOptions binary;
  /// Probe-frame point (m) inside the section at the start pose, where the segmentation starts
  /// (the user's click); without it the exact section of the phantom is used.
  std::optional<Eigen::Vector2d> seed_point;
};

struct ServoConfig {
  std::vector<std::string> feature_names;
  int sections = 1;  ///< sections stacked in the feature vector (METHOD 10.3)
  NormalSource normals = NormalSource::Model;
  /// The estimator's settings (the method's thesis tuning, overridden by `estimator:`); set
  /// exactly when `normals` is model-free.
  std::optional<estimation::ModelFreeConfig> estimator;
  ExcitationSettings excitation;
  ControlSettings control;
  /// `force:`, hybrid force/vision control (METHOD 10.4): the force loop's axis is left out of
  /// the vision law (control.law.excluded_axis). Unset: vision drives all six components.
  std::optional<ForceLoopParameters> force;
  /// `compensation:`, feed-forward of the object's motion (core/motion_compensation.hpp); none
  /// by default.
  MotionCompensationParameters compensation;
  /// The controller's estimate of the flange-to-probe (hand-eye) transform: `hand_eye.flange_T_probe`
  /// composed with `hand_eye.error` (flange_T_probe * error, the error in the probe frame). Probe
  /// twists become flange twists through it, and the odometry of the model-free estimators uses it.
  Pose flange_T_probe;
  SegmentationSettings segmentation;
  Capture capture = Capture::Exact;
  int contour_points = 400;  ///< points per section the servo works with (snake output, resampling)

  FeatureSet featureSet() const { return FeatureSet::fromNames(feature_names, sections); }
  bool modelFree() const { return normals != NormalSource::Model; }
};

std::string normalSourceName(NormalSource source);
std::string captureName(Capture capture);
/// "none", "snake", "binary" (the segmentation component's `method` values).
std::string segmentationName(Segmentation method);
/// The source of a `normals:` value; std::nullopt for anything else.
std::optional<NormalSource> normalSourceFromName(const std::string& name);
/// The estimation method of a model-free source (std::invalid_argument for Model).
estimation::Method estimationMethod(NormalSource source);

}  // namespace sonoservo::config
