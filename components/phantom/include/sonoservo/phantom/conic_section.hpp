#pragma once
// Closed-form section of a quadric F = oP^T M oP - 1 by the probe plane (METHOD 7.1): an ellipse
// (p - c)^T Q2 (p - c) = kappa in probe (x, y). Exact and smooth in the pose, so tests can use
// it as the oracle for the sampled slicer and for smooth areas.
#include <Eigen/Core>

#include "sonoservo/core/pose.hpp"
#include "sonoservo/phantom/shape.hpp"

namespace sonoservo::phantom {

struct ConicSection {
  Eigen::Matrix3d Q;       ///< R M R^T, the quadric in probe axes (R = sRo)
  Eigen::Vector3d t;       ///< object origin in the probe frame (sto)
  Eigen::Matrix2d Q2;      ///< top-left 2x2 block of Q
  Eigen::Vector2d centre;  ///< c = (tx, ty) + tz Q2^-1 q, also the section's centroid
  double kappa = 0.0;      ///< 1 - tz^2 (Q33 - q^T Q2^-1 q); the section exists iff kappa > 0

  bool exists() const { return kappa > 0.0; }
  /// Area pi kappa / sqrt(det Q2).
  double area() const;
  /// Polar radius about the centre: r(θ) = sqrt(kappa / (uθ^T Q2 uθ)).
  double radiusAt(double theta) const;
  /// The contour point at polar angle θ about the centre.
  Eigen::Vector2d pointAt(double theta) const;
  /// Unit normal (probe frame) at an image point: direction of 2 Q u, u = (x - tx, y - ty, -tz).
  Eigen::Vector3d unitNormalAt(const Eigen::Vector2d& image_point) const;
};

/// Section of the quadric with matrix M (object frame) posed at world_T_object, by the plane of
/// world_T_probe. M = diag(1/a_k^2) for an ellipsoid, I/R^2 for a sphere, diag(1/R^2, 1/R^2, 0) for
/// an infinite cylinder along Z. Throws std::invalid_argument when Q2 is not positive definite
/// (e.g. a cylinder axis parallel to the plane), or inputs are not finite.
ConicSection conicSection(const Eigen::Matrix3d& M, const Pose& world_T_object, const Pose& world_T_probe);

/// Same for a Sphere or Ellipsoid shape; throws std::invalid_argument for other kinds (a capped
/// cylinder's section is a conic only away from the caps: use the M overload explicitly).
ConicSection conicSection(const Shape& shape, const Pose& world_T_probe);

}  // namespace sonoservo::phantom
