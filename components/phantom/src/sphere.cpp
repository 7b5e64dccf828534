#include "shape_checks.hpp"
#include "sonoservo/phantom/primitives.hpp"

namespace sonoservo::phantom {

Sphere::Sphere(double radius, const Pose& world_T_shape) : Shape(world_T_shape), radius_(radius) {
  detail::requirePositive("radius", radius);
  detail::requireRigidPose(world_T_shape);
  inv_radius2_ = 1.0 / (radius * radius);
}

double Sphere::value(const Eigen::Vector3d& world_point) const {
  return localValue(world_T_shape_.inverseTransform(world_point));
}

Eigen::Vector3d Sphere::gradient(const Eigen::Vector3d& world_point) const {
  return world_T_shape_.rotation * localGradient(world_T_shape_.inverseTransform(world_point));
}

}  // namespace sonoservo::phantom
