#pragma once
// The body a simulated probe touches (scenario `contact:`, config::ContactSettings). The skin is a
// plane with outward normal n through a point o; the tissue on the side opposite n is elastic, a
// bed of independent springs and dampers under the transducer face (a Winkler foundation). The
// face is the segment x in [-w/2, w/2] of the probe frame's X axis (y = z = 0). A face point at x
// lies delta(x) = -n . (p(x) - o) below the skin and sinks at d(delta)/dt; where delta > 0 the tissue
// pushes it out along n with the line pressure
//   q(x) = max(0, (k delta(x) + c d(delta)/dt (x)) / w)        (N/m; tissue cannot pull)
// so a face pressed flat carries F = k delta + c d(delta)/dt (k: stiffness, N/m; c: damping, N s/m).
// delta and its rate are affine in x (rigid face), so the wrench is integrated in closed form.
//
// Acoustic coupling: an element images only while it touches the skin (delta(x) > 0), and only
// what lies in the tissue is imaged. A probe pressed deeper than its face is not modelled further
// (the housing does not touch the body).
#include <Eigen/Core>

#include "sonoservo/config/world_config.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/hardware/robot_driver.hpp"

namespace sonoservo::hardware::simulated {

/// The contact at one instant.
struct ContactState {
  double penetration = 0.0;  ///< m, depth of the face centre below the skin (negative: above it)
  /// Probe-frame x (m) of the part of the face that touches the skin: [coupled_from, coupled_to],
  /// empty when coupled_to <= coupled_from (no contact).
  double coupled_from = 0.0, coupled_to = 0.0;
  /// (fx, fy, fz, tx, ty, tz): what the tissue applies to the probe, probe frame, about the probe
  /// origin (N, N m). Zero out of contact.
  Wrench wrench = Wrench::Zero();

  bool inContact() const { return coupled_to > coupled_from; }
  /// N, the force pressing the face into the body (= |f|, along the outward normal).
  double normalForce() const { return wrench.head<3>().norm(); }
};

class ContactModel {
 public:
  /// Throws config::ConfigError (settings.validate()).
  explicit ContactModel(const config::ContactSettings& settings);

  /// The contact of a probe at world_T_probe moving with the body-frame twist (m/s, rad/s).
  ContactState at(const Pose& world_T_probe, const Twist& body_twist) const;
  /// m, depth of a world point below the skin (negative: outside the body).
  double depthOf(const Eigen::Vector3d& world_point) const { return -normal_.dot(world_point - point_); }
  /// Acoustic coupling: true when the image-plane point (probe frame, m) is imaged by a probe at
  /// world_T_probe in `state` (at(world_T_probe, ...)): its column's element touches the skin and
  /// the point lies in the tissue.
  bool imaged(const ContactState& state, const Pose& world_T_probe, const Eigen::Vector2d& point) const;
  const config::ContactSettings& settings() const { return settings_; }

 private:
  config::ContactSettings settings_;
  Eigen::Vector3d point_, normal_;
};

}  // namespace sonoservo::hardware::simulated
