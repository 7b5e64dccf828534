#pragma once
// The model-free normal pipeline the simulator calls once per frame (METHOD 9.9 step 6):
// resample the raw contour (9.2), move the points to {Ri} by odometry (9.3), update the L
// estimators (9.4-9.8), guard |K| (12.1) and report the health the controller acts on.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/estimation/normal_estimator.hpp"
#include "sonoservo/estimation/normal_guard.hpp"
#include "sonoservo/estimation/normal_outliers.hpp"
#include "sonoservo/estimation/odometry.hpp"
#include "sonoservo/estimation/parameters.hpp"
#include "sonoservo/estimation/resampling.hpp"
#include "sonoservo/estimation/status.hpp"

namespace sonoservo::estimation {

/// Limits of the safety checks (issue #3): what counts as a jump and as no excitation.
struct HealthLimits {
  /// Largest displacement (m) of a same-index point in {Ri} between frames before the frame is
  /// a "contour jump" fault (0 disables). Servo motion moves points ~0.4 mm per 40 ms frame.
  double max_point_jump = 5e-3;
  /// Probe motion per frame (m of translation + length_scale * rad of rotation) below which a
  /// frame brings no excitation.
  double min_probe_motion = 1e-7;
  /// Consecutive motionless frames after which the status says "degraded: no excitation".
  int still_frames_for_degraded = 5;
  /// Fraction of the L points hitting the |K| guard above which the status is degraded.
  double max_guarded_fraction = 0.25;
  void validate() const;  ///< throws std::invalid_argument naming the limit
};

/// Excitation gate of the estimator update (a project option; the thesis updates every frame).
/// Near convergence the probe moves a few micrometres per frame, far less than the segmentation
/// noise of real images: the same-index points then cluster in {Ri} and an update every frame
/// fits the noise, so the estimated normals drift (30-80 degrees on snake contours of B-mode
/// images at lambda 0.05). The gate skips the update until the probe has moved `min_motion`
/// since the last update, so every update sees points spread wider than the noise; skipped
/// frames re-evaluate the normals from the current estimate. The SLS start-up is never gated
/// (the open loop is its excitation).
struct UpdateGate {
  /// Probe motion (m of translation + length_scale * rad of rotation) since the last update
  /// below which the update is skipped; 0 updates every frame.
  double min_motion = 0.0;
  void validate() const;  ///< throws std::invalid_argument
};

struct ModelFreeConfig {
  Method method = Method::CurvedLine;
  EstimatorParameters estimator = EstimatorParameters::defaultsFor(Method::CurvedLine);
  ResamplingOptions resampling;
  KGuardOptions guard;
  NormalOutlierOptions outliers;
  HealthLimits health;
  UpdateGate gate;

  /// The thesis tuning of `method` with every other setting at its default.
  static ModelFreeConfig defaultsFor(Method method);
  void validate() const;  ///< throws (InvalidParameter / std::invalid_argument) naming the problem
};

struct ModelFreeResult {
  std::vector<Eigen::Vector2d> points;                 ///< the L resampled probe-frame points (empty if unusable)
  std::vector<Eigen::Vector3d> normals;                ///< estimated unit s∇F (probe frame); empty on Fault
  std::vector<Eigen::Vector2d> tangents;               ///< in-image tangents s_di used
  std::vector<Eigen::Vector3d> input_normals;          ///< input contour normals resampled (if it had any)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< centre of the polar resampling (METHOD 9.2)
  EstimationStatus status;
};

/// The estimated normals carried back to the vertices of the input contour, by linear
/// interpolation in the polar angle about the resampling centre (unit vectors). The features and
/// L can then be computed on the contour as delivered, the same polygon the desired features come
/// from: computing them on the polar resampling instead shifts s by its O(h^2) discretisation
/// difference, and the servo then converges to a pose some 1e-5 m away from the target.
std::vector<Eigen::Vector3d> normalsAtContourVertices(const ModelFreeResult& result,
                                                      const std::vector<Eigen::Vector2d>& vertices);

class ModelFreeNormals {
 public:
  explicit ModelFreeNormals(const ModelFreeConfig& config = {});

  /// One frame: the raw contour in the probe frame and world_T_probe from odometry. The first
  /// call freezes {Ri}. Bad input never throws: it yields a Fault status and leaves the
  /// estimator state untouched.
  ModelFreeResult update(const Contour& contour, const Pose& world_T_probe);
  void reset();  ///< forgets {Ri} and all estimates

  const NormalEstimator& estimator() const { return *estimator_; }
  const InitialFrame& initialFrame() const { return initial_frame_; }
  const ModelFreeConfig& config() const { return config_; }

 private:
  bool jumped(const Eigen::Matrix3Xd& points_initial, EstimationStatus& status) const;
  void trackExcitation(const Pose& world_T_probe, EstimationStatus& status);
  bool gated(const Pose& world_T_probe) const;  ///< true: skip this frame's update (UpdateGate)
  double motionBetween(const Pose& a, const Pose& b) const;

  ModelFreeConfig config_;
  std::unique_ptr<NormalEstimator> estimator_;
  NormalGuard guard_;
  InitialFrame initial_frame_;
  std::optional<Eigen::Matrix3Xd> previous_points_initial_;
  std::optional<Pose> previous_pose_;
  std::optional<Pose> last_update_pose_;  ///< world_T_probe of the last estimator update
  int still_frames_ = 0;
};

}  // namespace sonoservo::estimation
