#include "sonoservo/imaging/object_field.hpp"

#include <stdexcept>

namespace sonoservo::imaging {

FunctionField::FunctionField(std::function<double(const Eigen::Vector3d&)> function) : function_(std::move(function)) {
  if (!function_) throw std::invalid_argument("FunctionField: empty function");
}

LabelVolumeField::LabelVolumeField(std::shared_ptr<const Volume> labels, double threshold)
    : labels_(std::move(labels)), threshold_(threshold) {
  if (!labels_ || labels_->empty()) throw std::invalid_argument("LabelVolumeField: no label volume");
  if (!std::isfinite(threshold_)) throw std::invalid_argument("LabelVolumeField: threshold is not finite");
}

double LabelVolumeField::value(const Eigen::Vector3d& world_point) const {
  return threshold_ - labels_->sampleWorld(world_point, 0.0F);
}

double ellipsoidField(const Eigen::Vector3d& world_point, const Eigen::Vector3d& semi_axes, const Pose& world_T_shape) {
  const Eigen::Vector3d local = world_T_shape.inverseTransform(world_point);
  return local.cwiseQuotient(semi_axes).norm() - 1.0;
}

}  // namespace sonoservo::imaging
