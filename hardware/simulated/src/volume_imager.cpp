#include "sonoservo/hardware/simulated/volume_imager.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sonoservo/imaging/reslice.hpp"

namespace sonoservo::hardware::simulated {

VolumeImager::VolumeImager(std::shared_ptr<const imaging::Volume> volume, const ImageGeometry& geometry,
                           const VolumeImagerOptions& options)
    : volume_(std::move(volume)), geometry_(geometry), options_(options) {
  if (!volume_ || volume_->empty()) throw std::invalid_argument("volume imager: no volume (null or empty)");
  geometry_.validate();
  if (!std::isfinite(options_.window_low) || !std::isfinite(options_.window_high) ||
      !(options_.window_high > options_.window_low))
    throw std::invalid_argument("volume imager: window_high must exceed window_low (both finite)");
  if (!std::isfinite(options_.label_threshold))
    throw std::invalid_argument("volume imager: label_threshold is not finite");
  if (options_.binary.object_level == options_.binary.background_level)
    throw std::invalid_argument("volume imager: binary object_level and background_level must differ");
  if (options_.rendering == VolumeRendering::LabelsBMode)
    bmode_ = std::make_unique<imaging::BModeRenderer>(geometry_, options_.bmode);
}

cv::Mat VolumeImager::image(const Pose& world_T_probe, std::uint64_t frame_index) {
  const cv::Mat values = imaging::resliceVolume(*volume_, world_T_probe, geometry_, options_.outside_value);
  if (options_.rendering == VolumeRendering::Intensity) {
    cv::Mat image;
    const double scale = 255.0 / (options_.window_high - options_.window_low);
    values.convertTo(image, CV_8U, scale, -options_.window_low * scale);
    return image;
  }
  cv::Mat inside;
  cv::compare(values, options_.label_threshold, inside, cv::CMP_GT);
  if (options_.rendering == VolumeRendering::LabelsBMode)
    return bmode_->renderFromMask(inside, world_T_probe, frame_index);
  cv::Mat image(inside.size(), CV_8UC1, cv::Scalar(options_.binary.background_level));
  image.setTo(options_.binary.object_level, inside);
  return image;
}

}  // namespace sonoservo::hardware::simulated
