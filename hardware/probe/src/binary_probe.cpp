#include "sonoservo/hardware/binary_probe.hpp"

#include <stdexcept>

namespace sonoservo::hardware {

BinaryProbe::BinaryProbe(std::shared_ptr<const imaging::ObjectField> object, const ImageGeometry& geometry,
                         const BinaryProbeOptions& options)
    : object_(std::move(object)), geometry_(geometry), options_(options) {
  if (!object_) throw std::invalid_argument("binary probe: no object");
  geometry_.validate();
  if (options_.object_level == options_.background_level)
    throw std::invalid_argument("binary probe: object_level and background_level must differ");
  if (options_.mask.block_px < 1) throw std::invalid_argument("binary probe: mask.block_px must be at least 1");
}

cv::Mat BinaryProbe::acquire(const Pose& world_T_probe, std::uint64_t /*frame_index: noise-free*/) {
  const cv::Mat inside = imaging::sectionMask(*object_, world_T_probe, geometry_, options_.mask);
  cv::Mat image(inside.size(), CV_8UC1, cv::Scalar(options_.background_level));
  image.setTo(options_.object_level, inside);
  return image;
}

}  // namespace sonoservo::hardware
