#include <cmath>

#include "shape_checks.hpp"
#include "sonoservo/phantom/primitives.hpp"

namespace sonoservo::phantom {

Cylinder::Cylinder(double radius, double half_length, const Pose& world_T_shape)
    : Shape(world_T_shape), radius_(radius), half_length_(half_length) {
  detail::requirePositive("radius", radius);
  detail::requirePositive("half_length", half_length);
  detail::requireRigidPose(world_T_shape);
  inv_radius2_ = 1.0 / (radius * radius);
  inv_half_length2_ = 1.0 / (half_length * half_length);
}

double Cylinder::value(const Eigen::Vector3d& world_point) const {
  return localValue(world_T_shape_.inverseTransform(world_point));
}

Eigen::Vector3d Cylinder::gradient(const Eigen::Vector3d& world_point) const {
  return world_T_shape_.rotation * localGradient(world_T_shape_.inverseTransform(world_point));
}

Eigen::Vector3d Cylinder::localGradient(const Eigen::Vector3d& p) const {
  return localPieceGradient(activePiece(p), p);
}

double Cylinder::localPieceValue(int piece, const Eigen::Vector3d& p) const {
  return piece == kSidePiece ? sideTerm(p) : capTerm(p);
}

Eigen::Vector3d Cylinder::localPieceGradient(int piece, const Eigen::Vector3d& p) const {
  if (piece == kSidePiece) return {2.0 * inv_radius2_ * p.x(), 2.0 * inv_radius2_ * p.y(), 0.0};
  return {0.0, 0.0, 2.0 * inv_half_length2_ * p.z()};
}

double Cylinder::boundingRadius() const { return std::hypot(radius_, half_length_); }

}  // namespace sonoservo::phantom
