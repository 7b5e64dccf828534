#include "shape_checks.hpp"
#include "sonoservo/phantom/primitives.hpp"

namespace sonoservo::phantom {

Ellipsoid::Ellipsoid(const Eigen::Vector3d& semi_axes, const Pose& world_T_shape)
    : Shape(world_T_shape), semi_axes_(semi_axes) {
  for (int k = 0; k < 3; ++k) detail::requirePositive("semi_axes[" + std::to_string(k) + "]", semi_axes[k]);
  detail::requireRigidPose(world_T_shape);
  inv_axes2_ = semi_axes.cwiseAbs2().cwiseInverse();
}

double Ellipsoid::value(const Eigen::Vector3d& world_point) const {
  return localValue(world_T_shape_.inverseTransform(world_point));
}

Eigen::Vector3d Ellipsoid::gradient(const Eigen::Vector3d& world_point) const {
  return world_T_shape_.rotation * localGradient(world_T_shape_.inverseTransform(world_point));
}

}  // namespace sonoservo::phantom
