#pragma once
// Test oracle: the exact section of an ellipsoid by the probe plane (METHOD 7.1, closed form) and
// distances between a measured contour and it. Independent of the code under test.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "sonoservo/core/pose.hpp"
#include "sonoservo/imaging/object_field.hpp"

namespace sonoservo::imaging::testing {

struct Ellipsoid {
  Eigen::Vector3d semi_axes;
  Pose world_T_object;
  std::shared_ptr<ObjectField> field() const {
    return std::make_shared<FunctionField>(
        [e = *this](const Eigen::Vector3d& p) { return ellipsoidField(p, e.semi_axes, e.world_T_object); });
  }
};

struct EllipseSection {
  bool exists = false;
  Eigen::Vector2d centre;
  Eigen::Matrix2d axes;  ///< columns: unit directions of the semi-axes
  Eigen::Vector2d semi;  ///< semi-axis lengths
  double area() const { return M_PI * semi.x() * semi.y(); }
  Eigen::Vector2d point(double t) const {
    return centre + axes * Eigen::Vector2d(semi.x() * std::cos(t), semi.y() * std::sin(t));
  }
  std::vector<Eigen::Vector2d> dense(int n = 20000) const {
    std::vector<Eigen::Vector2d> pts(n);
    for (int i = 0; i < n; ++i) pts[i] = point(2.0 * M_PI * i / n);
    return pts;
  }
};

/// (p - c)^T Q2 (p - c) = kappa with Q = R M R^T, R, t = pose of the object in the probe frame.
inline EllipseSection sectionOf(const Ellipsoid& e, const Pose& world_T_probe) {
  const Pose probe_T_object = world_T_probe.inverse() * e.world_T_object;
  const Eigen::Matrix3d M = e.semi_axes.cwiseInverse().cwiseAbs2().asDiagonal();
  const Eigen::Matrix3d Q = probe_T_object.rotation * M * probe_T_object.rotation.transpose();
  const Eigen::Vector3d t = probe_T_object.translation;
  const Eigen::Matrix2d Q2 = Q.topLeftCorner<2, 2>();
  const Eigen::Vector2d q = Q.block<2, 1>(0, 2);
  const Eigen::Vector2d Q2inv_q = Q2.inverse() * q;
  EllipseSection s;
  const double kappa = 1.0 - t.z() * t.z() * (Q(2, 2) - q.dot(Q2inv_q));
  if (kappa <= 0.0) return s;
  s.exists = true;
  s.centre = t.head<2>() + t.z() * Q2inv_q;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Q2);
  s.axes = eig.eigenvectors();
  s.semi = (kappa / eig.eigenvalues().array()).sqrt();
  return s;
}

struct ContourError {
  double mean = 0.0, max = 0.0;  ///< m
  double area_error = 0.0;       ///< relative, signed
};

inline double shoelace(const std::vector<Eigen::Vector2d>& pts) {
  double a = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % pts.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

inline ContourError compare(const std::vector<Eigen::Vector2d>& measured, const EllipseSection& truth) {
  const auto dense = truth.dense();
  ContourError err;
  for (const auto& p : measured) {
    double best = 1e300;
    for (const auto& d : dense) best = std::min(best, (p - d).squaredNorm());
    const double dist = std::sqrt(best);
    err.mean += dist;
    err.max = std::max(err.max, dist);
  }
  err.mean /= static_cast<double>(measured.size());
  err.area_error = (std::abs(shoelace(measured)) - truth.area()) / truth.area();
  return err;
}

/// A probe whose image plane passes through the world point `centre`, at depth `depth` below the
/// probe origin, tilted by small angles.
inline Pose probeLookingAt(const Eigen::Vector3d& centre, double depth, const Eigen::Vector3d& rotation_vector) {
  Pose p;
  p.rotation = rotationFromVector(rotation_vector);
  p.translation = centre - p.rotation * Eigen::Vector3d(0.0, depth, 0.0);
  return p;
}

}  // namespace sonoservo::imaging::testing
