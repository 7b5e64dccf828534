#pragma once
// The built-in primitives (METHOD 7.1). Each F is scaled to be dimensionless and O(1) across the
// shape, so tolerances on |F| mean the same thing for every primitive.
#include <algorithm>

#include "sonoservo/phantom/shape.hpp"

namespace sonoservo::phantom {

/// Sphere of radius R about the shape origin: F = |P|^2 / R^2 - 1 (METHOD 3.36).
class Sphere final : public Shape {
 public:
  Sphere(double radius, const Pose& world_T_shape);
  double value(const Eigen::Vector3d& world_point) const override;
  Eigen::Vector3d gradient(const Eigen::Vector3d& world_point) const override;
  double localValue(const Eigen::Vector3d& p) const override { return p.squaredNorm() * inv_radius2_ - 1.0; }
  Eigen::Vector3d localGradient(const Eigen::Vector3d& p) const override { return 2.0 * inv_radius2_ * p; }
  double boundingRadius() const override { return radius_; }
  std::string kind() const override { return "sphere"; }
  bool isConvex() const override { return true; }
  double radius() const { return radius_; }

 private:
  double radius_;
  double inv_radius2_;
};

/// Ellipsoid with semi-axes (a, b, c) along the shape axes: F = Σ (x_k / a_k)^2 - 1 (METHOD 4.31),
/// gradient 2 M P with M = diag(1/a_k^2) (METHOD 4.32).
class Ellipsoid final : public Shape {
 public:
  Ellipsoid(const Eigen::Vector3d& semi_axes, const Pose& world_T_shape);
  double value(const Eigen::Vector3d& world_point) const override;
  Eigen::Vector3d gradient(const Eigen::Vector3d& world_point) const override;
  double localValue(const Eigen::Vector3d& p) const override { return p.cwiseAbs2().dot(inv_axes2_) - 1.0; }
  Eigen::Vector3d localGradient(const Eigen::Vector3d& p) const override { return 2.0 * p.cwiseProduct(inv_axes2_); }
  double boundingRadius() const override { return semi_axes_.maxCoeff(); }
  std::string kind() const override { return "ellipsoid"; }
  bool isConvex() const override { return true; }
  const Eigen::Vector3d& semiAxes() const { return semi_axes_; }

 private:
  Eigen::Vector3d semi_axes_;
  Eigen::Vector3d inv_axes2_;
};

/// Finite capped cylinder: radius R about the shape Z axis, from z = -H to z = +H.
/// F = max(r^2/R^2 - 1, z^2/H^2 - 1): both terms are zero on their own part of the surface and
/// negative inside, so the side and the flat caps are both exact. The gradient is the active
/// term's (radial on the side, ±Z on the caps; the side wins on the rim, where they tie).
class Cylinder final : public Shape {
 public:
  Cylinder(double radius, double half_length, const Pose& world_T_shape);
  double value(const Eigen::Vector3d& world_point) const override;
  Eigen::Vector3d gradient(const Eigen::Vector3d& world_point) const override;
  double localValue(const Eigen::Vector3d& p) const override { return std::max(sideTerm(p), capTerm(p)); }
  Eigen::Vector3d localGradient(const Eigen::Vector3d& p) const override;
  double boundingRadius() const override;
  std::string kind() const override { return "cylinder"; }
  bool isConvex() const override { return true; }
  /// Piece 0 is the side term, piece 1 the caps term (both caps: z^2/H^2 - 1 vanishes on each).
  static constexpr int kSidePiece = 0;
  static constexpr int kCapPiece = 1;
  int pieceCount() const override { return 2; }
  int activePiece(const Eigen::Vector3d& p) const override {
    return sideTerm(p) >= capTerm(p) ? kSidePiece : kCapPiece;
  }
  double localPieceValue(int piece, const Eigen::Vector3d& p) const override;
  Eigen::Vector3d localPieceGradient(int piece, const Eigen::Vector3d& p) const override;
  double radius() const { return radius_; }
  double halfLength() const { return half_length_; }

 private:
  double sideTerm(const Eigen::Vector3d& p) const { return (p.x() * p.x() + p.y() * p.y()) * inv_radius2_ - 1.0; }
  double capTerm(const Eigen::Vector3d& p) const { return p.z() * p.z() * inv_half_length2_ - 1.0; }
  double radius_;
  double half_length_;
  double inv_radius2_;
  double inv_half_length2_;
};

}  // namespace sonoservo::phantom
