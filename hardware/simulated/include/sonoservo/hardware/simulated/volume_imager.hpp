#pragma once
// Imaging that reslices a loaded volume at its pose (the thesis's volume simulator, METHOD 10.2):
// an intensity volume gives the image directly (grey window -> 0..255); a label volume gives a
// binary image, or feeds its section to the B-mode model.
#include <memory>

#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"
#include "sonoservo/imaging/bmode_model.hpp"
#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::hardware::simulated {

enum class VolumeRendering { Intensity, LabelsBinary, LabelsBMode };

struct VolumeImagerOptions {
  VolumeRendering rendering = VolumeRendering::Intensity;
  float window_low = 0.0F;     ///< Intensity: value shown black
  float window_high = 255.0F;  ///< Intensity: value shown white
  float outside_value = 0.0F;  ///< value outside the volume (before the window)
  float label_threshold = 0.5F;
  BinaryImagerOptions binary;      ///< LabelsBinary grey levels
  imaging::BModeParameters bmode;  ///< LabelsBMode model
};

class VolumeImager : public Imager {
 public:
  /// Throws std::invalid_argument for a null/empty volume, bad geometry or window.
  VolumeImager(std::shared_ptr<const imaging::Volume> volume, const ImageGeometry& geometry,
               const VolumeImagerOptions& options = {});
  ImageGeometry geometry() const override { return geometry_; }
  cv::Mat image(const Pose& world_T_probe, std::uint64_t frame_index) override;
  std::string name() const override { return "volume"; }

 private:
  std::shared_ptr<const imaging::Volume> volume_;
  ImageGeometry geometry_;
  VolumeImagerOptions options_;
  std::unique_ptr<imaging::BModeRenderer> bmode_;
};

}  // namespace sonoservo::hardware::simulated
