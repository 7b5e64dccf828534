#include "sonoservo/hardware/simulated/binary_imager.hpp"

#include <cmath>
#include <stdexcept>

#include "sonoservo/imaging/anti_aliased_section.hpp"

namespace sonoservo::hardware::simulated {

BinaryImager::BinaryImager(std::shared_ptr<const imaging::ObjectField> object, const ImageGeometry& geometry,
                           const BinaryImagerOptions& options)
    : object_(std::move(object)), geometry_(geometry), options_(options) {
  if (!object_) throw std::invalid_argument("binary imager: no object");
  geometry_.validate();
  if (options_.object_level == options_.background_level)
    throw std::invalid_argument("binary imager: object_level and background_level must differ");
  if (options_.mask.block_px < 1) throw std::invalid_argument("binary imager: mask.block_px must be at least 1");
  if (!(options_.edge_px >= 0.0) || !std::isfinite(options_.edge_px))
    throw std::invalid_argument("binary imager: edge_px must be 0 (hard edges) or a positive number of pixels");
}

cv::Mat BinaryImager::image(const Pose& world_T_probe, std::uint64_t /*frame_index: noise-free*/) {
  const cv::Mat coverage =
      options_.edge_px > 0.0
          ? imaging::antiAliasedSection(*object_, world_T_probe, geometry_, {options_.edge_px, options_.mask})
          : imaging::sectionMask(*object_, world_T_probe, geometry_, options_.mask);
  // grey = background + (object - background) * coverage / 255
  const double contrast = (static_cast<double>(options_.object_level) - options_.background_level) / 255.0;
  cv::Mat image;
  coverage.convertTo(image, CV_8UC1, contrast, options_.background_level);
  return image;
}

}  // namespace sonoservo::hardware::simulated
