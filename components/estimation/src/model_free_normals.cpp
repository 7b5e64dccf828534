#include "sonoservo/estimation/model_free_normals.hpp"

#include <cmath>
#include <sstream>

namespace sonoservo::estimation {

void HealthLimits::validate() const {
  if (!(max_point_jump >= 0.0) || !std::isfinite(max_point_jump))
    throw std::invalid_argument("health limit 'max_point_jump' must be finite and >= 0");
  if (!(min_probe_motion >= 0.0) || !std::isfinite(min_probe_motion))
    throw std::invalid_argument("health limit 'min_probe_motion' must be finite and >= 0");
  if (still_frames_for_degraded < 1)
    throw std::invalid_argument("health limit 'still_frames_for_degraded' must be >= 1");
  if (!(max_guarded_fraction >= 0.0 && max_guarded_fraction <= 1.0))
    throw std::invalid_argument("health limit 'max_guarded_fraction' must lie in [0, 1]");
}

void UpdateGate::validate() const {
  if (!(min_motion >= 0.0) || !std::isfinite(min_motion))
    throw std::invalid_argument("update gate 'min_motion' must be finite and >= 0");
}

ModelFreeConfig ModelFreeConfig::defaultsFor(Method method) {
  ModelFreeConfig config;
  config.method = method;
  config.estimator = EstimatorParameters::defaultsFor(method);
  return config;
}

void ModelFreeConfig::validate() const {
  estimator.validate(parameterDimension(method));
  resampling.validate();
  guard.validate();
  outliers.validate();
  health.validate();
  gate.validate();
}

namespace {
const ModelFreeConfig& validated(const ModelFreeConfig& config) {
  config.validate();
  return config;
}
}  // namespace

ModelFreeNormals::ModelFreeNormals(const ModelFreeConfig& config)
    : config_(validated(config)),
      estimator_(makeNormalEstimator(config.method, config.estimator, config.resampling.point_count)),
      guard_(config.guard) {}

void ModelFreeNormals::reset() {
  estimator_->reset();
  guard_.reset();
  initial_frame_.reset();
  previous_points_initial_.reset();
  previous_pose_.reset();
  last_update_pose_.reset();
  still_frames_ = 0;
}

bool ModelFreeNormals::jumped(const Eigen::Matrix3Xd& points_initial, EstimationStatus& status) const {
  if (config_.health.max_point_jump <= 0.0 || !previous_points_initial_) return false;
  Eigen::Index worst = 0;
  const double largest = (points_initial - *previous_points_initial_).colwise().norm().maxCoeff(&worst);
  if (largest <= config_.health.max_point_jump) return false;
  std::ostringstream why;
  why << "contour jumped: point " << worst << " moved " << largest << " m in {Ri} (limit "
      << config_.health.max_point_jump << " m)";
  status.downgrade(Health::Fault, why.str());
  return true;
}

// Probe motion between two poses: m of translation + length_scale * rad of rotation.
double ModelFreeNormals::motionBetween(const Pose& a, const Pose& b) const {
  return positionDistance(a, b) + config_.estimator.length_scale * rotationDistance(a, b);
}

void ModelFreeNormals::trackExcitation(const Pose& world_T_probe, EstimationStatus& status) {
  if (previous_pose_)
    still_frames_ =
        motionBetween(*previous_pose_, world_T_probe) < config_.health.min_probe_motion ? still_frames_ + 1 : 0;
  previous_pose_ = world_T_probe;
  if (still_frames_ >= config_.health.still_frames_for_degraded)
    status.downgrade(Health::Degraded, "no excitation: probe still for " + std::to_string(still_frames_) + " frames");
}

// The SLS start-up is never gated: the open loop is its excitation, and gating it would only
// stretch the open loop (tried on X4: worse, the probe drifts further from the target).
bool ModelFreeNormals::gated(const Pose& world_T_probe) const {
  if (config_.gate.min_motion <= 0.0 || !last_update_pose_ || estimator_->warmingUp()) return false;
  return motionBetween(*last_update_pose_, world_T_probe) < config_.gate.min_motion;
}

std::vector<Eigen::Vector3d> normalsAtContourVertices(const ModelFreeResult& result,
                                                      const std::vector<Eigen::Vector2d>& vertices) {
  const std::size_t count = result.normals.size();
  std::vector<Eigen::Vector3d> out(vertices.size(), Eigen::Vector3d::Zero());
  if (count == 0) return out;
  const double step = 2.0 * M_PI / static_cast<double>(count);  // resampled index i sits at angle i * step
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const Eigen::Vector2d d = vertices[k] - result.centroid;
    double angle = std::atan2(d.y(), d.x());
    if (angle < 0.0) angle += 2.0 * M_PI;
    const double position = angle / step;
    const std::size_t lower = static_cast<std::size_t>(std::floor(position)) % count;
    const double fraction = position - std::floor(position);
    const Eigen::Vector3d mixed =
        (1.0 - fraction) * result.normals[lower] + fraction * result.normals[(lower + 1) % count];
    out[k] = mixed.squaredNorm() > 0.0 ? Eigen::Vector3d(mixed.normalized()) : result.normals[lower];
  }
  return out;
}

ModelFreeResult ModelFreeNormals::update(const Contour& contour, const Pose& world_T_probe) {
  ModelFreeResult result;
  EstimationStatus& status = result.status;
  status.health = Health::Ok;
  status.frames_used = estimator_->framesUsed();
  if (!world_T_probe.allFinite()) {
    status.downgrade(Health::Fault, "probe pose is not finite");
    return result;
  }
  const Pose initial_T_probe = initial_frame_.initialTProbe(world_T_probe);  // freezes {Ri} once

  ResampledContour resampled;
  try {
    resampled = resampleContour(contour, config_.resampling);
  } catch (const InvalidContour& error) {
    status.downgrade(Health::Fault, std::string("section lost or invalid: ") + error.what());
    return result;
  }
  result.points = resampled.points;
  result.centroid = resampled.centroid;
  result.tangents = resampled.tangents;
  result.input_normals = resampled.normals;
  if (!resampled.star_shaped)
    status.downgrade(Health::Degraded, "section not star-shaped about its centroid (outermost crossings used)");

  EstimationFrame frame;
  frame.points_initial = imagePointsInInitialFrame(resampled.points, initial_T_probe);
  frame.image_tangents.resize(2, static_cast<Eigen::Index>(resampled.tangents.size()));
  for (std::size_t i = 0; i < resampled.tangents.size(); ++i) frame.image_tangents.col(i) = resampled.tangents[i];
  frame.probe_R_initial = initial_T_probe.rotation.transpose();  // sRi = (iRs)^T

  const bool jump = jumped(frame.points_initial, status);
  previous_points_initial_ = frame.points_initial;  // a lasting jump is accepted from the next frame on
  if (jump) return result;
  trackExcitation(world_T_probe, status);

  if (gated(world_T_probe)) {
    estimator_->evaluate(frame);
  } else {
    estimator_->update(frame);
    last_update_pose_ = world_T_probe;
  }
  status.frames_used = estimator_->framesUsed();
  status.repaired_points = estimator_->repairedPoints();
  if (status.repaired_points > 0)
    status.downgrade(Health::Degraded,
                     std::to_string(status.repaired_points) + " point updates were non-finite and undone");
  if (!estimator_->stateFinite()) {
    status.downgrade(Health::Fault, "estimator state is not finite");
    return result;
  }
  if (estimator_->warmingUp())
    status.downgrade(Health::WarmingUp, "SLS start-up " + std::to_string(estimator_->framesUsed()) + "/" +
                                            std::to_string(config_.estimator.n_ls));

  Eigen::Matrix3Xd normals = estimator_->normals();
  status.outlier_points =
      replaceNormalOutliers(normals, config_.outliers);  // before |K|: the guard sees the repaired normals
  status.guarded_points = guard_.apply(normals, frame.image_tangents);
  if (status.guarded_points > config_.health.max_guarded_fraction * static_cast<double>(normals.cols()))
    status.downgrade(Health::Degraded, std::to_string(status.guarded_points) + " points hit the |K| guard");
  result.normals.resize(static_cast<std::size_t>(normals.cols()));
  for (Eigen::Index i = 0; i < normals.cols(); ++i) result.normals[static_cast<std::size_t>(i)] = normals.col(i);
  return result;
}

}  // namespace sonoservo::estimation
