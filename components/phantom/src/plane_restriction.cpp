#include "plane_restriction.hpp"

#include <cmath>
#include <limits>

namespace sonoservo::phantom::detail {

ShapeInPlane::ShapeInPlane(const Shape& shape, std::size_t phantom_index, const Pose& world_T_probe)
    : shape_(&shape), phantom_index_(phantom_index) {
  const Pose& world_T_shape = shape.pose();
  shape_R_probe_ = world_T_shape.rotation.transpose() * world_T_probe.rotation;
  in_plane_axes_ = shape_R_probe_.leftCols<2>();
  probe_origin_ = world_T_shape.inverseTransform(world_T_probe.translation);
  const Eigen::Vector3d shape_centre_in_probe = world_T_probe.inverseTransform(world_T_shape.translation);
  disk_centre_ = shape_centre_in_probe.head<2>();
  const double radius = shape.boundingRadius();
  const double height = shape_centre_in_probe.z();
  disk_radius_ = std::abs(height) < radius ? std::sqrt(radius * radius - height * height) : 0.0;
}

Box2 ShapeInPlane::diskBox() const {
  const Eigen::Vector2d half = Eigen::Vector2d::Constant(disk_radius_);
  return {disk_centre_ - half, disk_centre_ + half};
}

std::size_t PlaneUnion::owner(const Eigen::Vector2d& p) const {
  std::size_t best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const double f = shapes[k]->value(p);
    if (f < best_value) {
      best_value = f;
      best = k;
    }
  }
  return best;
}

Box2 PlaneUnion::diskBox() const {
  Box2 box = shapes.front()->diskBox();
  for (const auto* shape : shapes) box = box.merged(shape->diskBox());
  return box;
}

}  // namespace sonoservo::phantom::detail
