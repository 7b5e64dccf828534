#pragma once
// Simulated B-mode imaging (issue 5 item 1): speckle fixed in the tissue, echogenicity contrast,
// boundary rim, attenuation, PSF, envelope and log compression (imaging/bmode_model.hpp).
#include <memory>

#include "sonoservo/hardware/simulated/imager.hpp"
#include "sonoservo/imaging/bmode_model.hpp"

namespace sonoservo::hardware::simulated {

class BModeImager : public Imager {
 public:
  /// Throws std::invalid_argument for a null object or bad geometry / parameters.
  BModeImager(std::shared_ptr<const imaging::ObjectField> object, const ImageGeometry& geometry,
              const imaging::BModeParameters& parameters = {});
  ImageGeometry geometry() const override { return renderer_.geometry(); }
  cv::Mat image(const Pose& world_T_probe, std::uint64_t frame_index) override;
  std::string name() const override { return "bmode"; }
  const imaging::BModeParameters& parameters() const { return renderer_.parameters(); }

 private:
  std::shared_ptr<const imaging::ObjectField> object_;
  imaging::BModeRenderer renderer_;
};

}  // namespace sonoservo::hardware::simulated
