#include "sonoservo/hardware/simulated/bmode_imager.hpp"

#include <stdexcept>

namespace sonoservo::hardware::simulated {

BModeImager::BModeImager(std::shared_ptr<const imaging::ObjectField> object, const ImageGeometry& geometry,
                         const imaging::BModeParameters& parameters)
    : object_(std::move(object)), renderer_(geometry, parameters) {
  if (!object_) throw std::invalid_argument("B-mode imager: no object");
}

cv::Mat BModeImager::image(const Pose& world_T_probe, std::uint64_t frame_index) {
  return renderer_.render(*object_, world_T_probe, frame_index);
}

}  // namespace sonoservo::hardware::simulated
