#include "sonoservo/core/object_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sonoservo {
inline namespace core {

ObjectMotion ObjectMotion::periodic(const Vector6d& amplitude, double period, double phase,
                                    const Eigen::Vector3d& centre) {
  if (!amplitude.allFinite()) throw std::invalid_argument("motion.amplitude: must be finite");
  if (!(period > 0.0) || !std::isfinite(period)) throw std::invalid_argument("motion.period: must be > 0 s");
  if (!std::isfinite(phase)) throw std::invalid_argument("motion.phase: must be finite");
  if (!centre.allFinite()) throw std::invalid_argument("motion.centre: must be finite");
  ObjectMotion m;
  m.kind_ = Kind::Periodic;
  m.amplitude_ = amplitude;
  m.period_ = period;
  m.phase_ = phase;
  m.centre_ = centre;
  return m;
}

ObjectMotion ObjectMotion::waypoints(std::vector<double> times, std::vector<Vector6d> displacements,
                                     const Eigen::Vector3d& centre) {
  if (times.empty()) throw std::invalid_argument("motion.times: at least one waypoint");
  if (times.size() != displacements.size())
    throw std::invalid_argument("motion.poses: " + std::to_string(displacements.size()) + " poses for " +
                                std::to_string(times.size()) + " times");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i])) throw std::invalid_argument("motion.times: must be finite");
    if (i > 0 && !(times[i] > times[i - 1])) throw std::invalid_argument("motion.times: must increase strictly");
    if (!displacements[i].allFinite()) throw std::invalid_argument("motion.poses: must be finite");
  }
  if (!centre.allFinite()) throw std::invalid_argument("motion.centre: must be finite");
  ObjectMotion m;
  m.kind_ = Kind::Waypoints;
  m.centre_ = centre;
  m.times_ = std::move(times);
  m.points_ = std::move(displacements);
  const std::size_t n = m.times_.size();
  m.tangents_.assign(n, Vector6d::Zero());  // the hand starts and ends at rest
  for (std::size_t i = 1; i + 1 < n; ++i)
    m.tangents_[i] = (m.points_[i + 1] - m.points_[i - 1]) / (m.times_[i + 1] - m.times_[i - 1]);
  return m;
}

Vector6d ObjectMotion::displacementVector(double t) const {
  switch (kind_) {
    case Kind::None: return Vector6d::Zero();
    case Kind::Periodic: return amplitude_ * std::sin(2.0 * std::numbers::pi * t / period_ + phase_);
    case Kind::Waypoints: break;
  }
  if (t <= times_.front()) return points_.front();
  if (t >= times_.back()) return points_.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i];
  const double u = (t - times_[i]) / h;
  // Cubic Hermite basis on [0, 1].
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  return h00 * points_[i] + h10 * h * tangents_[i] + h01 * points_[i + 1] + h11 * h * tangents_[i + 1];
}

Pose ObjectMotion::displacement(double t) const {
  if (kind_ == Kind::None) return Pose::identity();
  const Vector6d d = displacementVector(t);
  Vector6d rotation_only = Vector6d::Zero();
  rotation_only.tail<3>() = d.tail<3>();
  const Pose rotation = Pose::fromVector(rotation_only);
  // Rotation about the centre c, then the translation: p -> R (p - c) + c + d_xyz.
  Pose out = rotation;
  out.translation = centre_ - rotation.rotation * centre_ + d.head<3>();
  return out;
}

}  // namespace core
}  // namespace sonoservo
