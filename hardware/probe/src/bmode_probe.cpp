#include "sonoservo/hardware/bmode_probe.hpp"

#include <stdexcept>

namespace sonoservo::hardware {

BModeProbe::BModeProbe(std::shared_ptr<const imaging::ObjectField> object, const ImageGeometry& geometry,
                       const imaging::BModeParameters& parameters)
    : object_(std::move(object)), renderer_(geometry, parameters) {
  if (!object_) throw std::invalid_argument("B-mode probe: no object");
}

cv::Mat BModeProbe::acquire(const Pose& world_T_probe, std::uint64_t frame_index) {
  return renderer_.render(*object_, world_T_probe, frame_index);
}

}  // namespace sonoservo::hardware
