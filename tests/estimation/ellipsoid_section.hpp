#pragma once
// Test oracle: exact sections of an ellipsoid by the probe plane (METHOD 7.1 closed form),
// independent of the phantom slicer and of the code under test.
#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::estimation::testing {

struct Ellipsoid {
  Eigen::Vector3d semi_axes{0.01, 0.025, 0.04};  // SCENARIOS 0, in metres
  Pose world_T_object = Pose::identity();

  struct Conic {
    Eigen::Matrix3d Q;       // F = u^T Q u - 1 in the probe frame
    Eigen::Vector3d t;       // object centre in the probe frame
    Eigen::Vector2d centre;  // c
    double kappa;            // section exists iff kappa > 0
    Eigen::Matrix2d Q2;
  };

  Conic conic(const Pose& world_T_probe) const {
    const Pose probe_T_object = world_T_probe.inverse() * world_T_object;
    Conic c;
    const Eigen::Matrix3d M = semi_axes.cwiseInverse().cwiseAbs2().asDiagonal();
    c.Q = probe_T_object.rotation * M * probe_T_object.rotation.transpose();
    c.t = probe_T_object.translation;
    c.Q2 = c.Q.topLeftCorner<2, 2>();
    const Eigen::Vector2d q = c.Q.block<2, 1>(0, 2);
    const Eigen::Vector2d Q2_inv_q = c.Q2.ldlt().solve(q);
    c.centre = c.t.head<2>() + c.t.z() * Q2_inv_q;
    c.kappa = 1.0 - c.t.z() * c.t.z() * (c.Q(2, 2) - q.dot(Q2_inv_q));
    return c;
  }

  /// Unit outward normal s∇F at a probe-frame image point (2 Q u, METHOD 7.1).
  Eigen::Vector3d normalAt(const Pose& world_T_probe, const Eigen::Vector2d& p) const {
    const Conic c = conic(world_T_probe);
    const Eigen::Vector3d u(p.x() - c.t.x(), p.y() - c.t.y(), -c.t.z());
    return (2.0 * c.Q * u).normalized();
  }

  /// The section as a polygon of `count` vertices at irregular polar angles starting at
  /// `start_angle` (so the code under test must resample), counter-clockwise or not, with exact
  /// normals, and optional Gaussian noise of std-dev `noise` (m) on the coordinates.
  Contour section(const Pose& world_T_probe, int count, double start_angle = 0.37, bool counter_clockwise = true,
                  double noise = 0.0, std::mt19937* rng = nullptr) const {
    const Conic c = conic(world_T_probe);
    Contour contour;
    if (!(c.kappa > 0.0)) return contour;
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int j = 0; j < count; ++j) {
      const double s = static_cast<double>(j) / count;
      const double theta = start_angle + 2.0 * M_PI * (s + 0.02 * std::sin(2.0 * M_PI * 3.0 * s));  // irregular spacing
      const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
      Eigen::Vector2d p = c.centre + std::sqrt(c.kappa / u.dot(c.Q2 * u)) * u;
      const Eigen::Vector3d normal = normalAt(world_T_probe, p);
      if (noise > 0.0 && rng) p += noise * Eigen::Vector2d(gauss(*rng), gauss(*rng));
      contour.points.push_back(p);
      contour.normals.push_back(normal);
    }
    if (!counter_clockwise) {
      std::reverse(contour.points.begin(), contour.points.end());
      std::reverse(contour.normals.begin(), contour.normals.end());
    }
    return contour;
  }
};

/// Sign-free angle (rad) between two directions (METHOD 9.11 alternative).
inline double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c));
}

inline double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * (values.size() - 1))];
}

/// The start pose used by the ellipsoid runs: image plane z_world = 0.01, probe 4 cm above the
/// section so that depths are positive; a generic small tilt.
inline Pose ellipsoidStartPose() {
  Vector6d v;
  v << 0.0, -0.045, 0.01, 0.15, -0.1, 0.05;
  return Pose::fromVector(v);
}

/// Constant probe twist with translation and rotation (SCENARIOS 1b: "the motion includes rotation").
inline Twist ellipsoidCrossingTwist() {
  Twist v;
  v << -0.001, 0.0005, -0.002, 0.02, -0.03, 0.01;
  return v;
}

}  // namespace sonoservo::estimation::testing
