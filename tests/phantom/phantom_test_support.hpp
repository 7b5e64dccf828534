#pragma once
// Shared fixtures for the phantom tests: poses and the phantom-frame value of a probe point.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "sonoservo/core/pose.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::phantom::testing {

inline Pose poseOf(double x, double y, double z, double tux, double tuy, double tuz) {
  Vector6d v;
  v << x, y, z, tux, tuy, tuz;
  return Pose::fromVector(v);
}

/// A probe pose whose plane passes at `offset` from the world origin with a random orientation.
inline Pose randomProbePose(std::mt19937& rng, double max_offset) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d rotation_vector(unit(rng) * 1.5, unit(rng) * 1.5, unit(rng) * 1.5);
  Pose pose = Pose::fromVector((Vector6d() << 0, 0, 0, rotation_vector).finished());
  // Slide the probe in its own plane (changes nothing about the section) and off it by the offset.
  const Eigen::Vector3d in_probe(unit(rng) * 0.02, unit(rng) * 0.02, unit(rng) * max_offset);
  pose.translation = -(pose.rotation * in_probe);
  return pose;
}

inline Eigen::Vector3d worldPoint(const Pose& world_T_probe, const Eigen::Vector2d& image_point) {
  return world_T_probe.transform(Eigen::Vector3d(image_point.x(), image_point.y(), 0.0));
}

inline double signedAreaOf(const std::vector<Eigen::Vector2d>& points) {
  double twice = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    const auto& q = points[(k + 1) % points.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

}  // namespace sonoservo::phantom::testing
