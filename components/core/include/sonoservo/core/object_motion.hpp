#pragma once
// The motion of the imaged object (issue #13: breathing, a tray moved by hand): a rigid
// displacement D(t) of the object from its reference pose, world_T_world, so that a point p of the
// object at rest lies at D(t) p at time t. The probe at world_T_probe then sees the object at rest
// from D(t)^-1 world_T_probe. Targets, s* and the pose errors refer to the object at rest (D = I).
//
// Two kinds:
//  * periodic: the displacement vector d(t) = amplitude * sin(2 pi t / period + phase)
//    (x, y, z in m, then the rotation vector in rad), the rotation about `centre` (world, m);
//  * waypoints: displacement vectors at increasing times, joined by a C1 cubic (Catmull-Rom
//    tangents, zero velocity at the ends), held before the first time and after the last.
// D(t) = Translation(d_xyz) * [rotation exp(d_tu) about centre].
#include <vector>

#include "sonoservo/core/pose.hpp"

namespace sonoservo {
inline namespace core {

class ObjectMotion {
 public:
  enum class Kind { None, Periodic, Waypoints };

  /// No motion: D(t) = I.
  ObjectMotion() = default;
  /// Throws std::invalid_argument for a non-finite amplitude or phase, period <= 0.
  static ObjectMotion periodic(const Vector6d& amplitude, double period, double phase,
                               const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
  /// Throws std::invalid_argument for fewer than one waypoint, times not strictly increasing,
  /// different sizes, non-finite values.
  static ObjectMotion waypoints(std::vector<double> times, std::vector<Vector6d> displacements,
                                const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

  Kind kind() const { return kind_; }
  bool moving() const { return kind_ != Kind::None; }
  /// d(t): (x, y, z) m, (tux, tuy, tuz) rad.
  Vector6d displacementVector(double t) const;
  /// D(t), world_T_world.
  Pose displacement(double t) const;
  /// The pose of the probe relative to the object at rest: D(t)^-1 world_T_probe.
  Pose objectView(const Pose& world_T_probe, double t) const { return displacement(t).inverse() * world_T_probe; }

  const Vector6d& amplitude() const { return amplitude_; }
  double period() const { return period_; }

 private:
  Kind kind_ = Kind::None;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  Vector6d amplitude_ = Vector6d::Zero();
  double period_ = 1.0, phase_ = 0.0;
  std::vector<double> times_;
  std::vector<Vector6d> points_, tangents_;  ///< waypoint values and their Catmull-Rom slopes (per s)
};

}  // namespace core
}  // namespace sonoservo
