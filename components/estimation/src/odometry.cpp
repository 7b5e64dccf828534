#include "sonoservo/estimation/odometry.hpp"

#include <stdexcept>

namespace sonoservo::estimation {

Pose InitialFrame::initialTProbe(const Pose& world_T_probe) {
  if (!world_T_probe.allFinite()) throw std::invalid_argument("odometry: probe pose is not finite");
  if (!world_T_initial_) world_T_initial_ = world_T_probe;  // {Ri} frozen at t0 (METHOD 1.1)
  return world_T_initial_->inverse() * world_T_probe;
}

const Pose& InitialFrame::worldTInitial() const {
  if (!world_T_initial_) throw std::logic_error("odometry: initial frame not frozen yet");
  return *world_T_initial_;
}

Eigen::Matrix3Xd imagePointsInInitialFrame(const std::vector<Eigen::Vector2d>& image_points,
                                           const Pose& initial_T_probe) {
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(image_points.size()));
  for (std::size_t i = 0; i < image_points.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) =
        initial_T_probe.transform(Eigen::Vector3d(image_points[i].x(), image_points[i].y(), 0.0));  // (METHOD 9.3)
  return out;
}

}  // namespace sonoservo::estimation
