#pragma once
// Simulated B-mode probe (issue 5 item 1): speckle fixed in the tissue, echogenicity contrast,
// boundary rim, attenuation, PSF, envelope and log compression (imaging/bmode_model.hpp).
#include <memory>

#include "sonoservo/hardware/probe_driver.hpp"
#include "sonoservo/imaging/bmode_model.hpp"

namespace sonoservo::hardware {

class BModeProbe : public ProbeDriver {
 public:
  /// Throws std::invalid_argument for a null object or bad geometry / parameters.
  BModeProbe(std::shared_ptr<const imaging::ObjectField> object, const ImageGeometry& geometry,
             const imaging::BModeParameters& parameters = {});
  ImageGeometry geometry() const override { return renderer_.geometry(); }
  cv::Mat acquire(const Pose& world_T_probe, std::uint64_t frame_index) override;
  std::string name() const override { return "bmode"; }
  const imaging::BModeParameters& parameters() const { return renderer_.parameters(); }

 private:
  std::shared_ptr<const imaging::ObjectField> object_;
  imaging::BModeRenderer renderer_;
};

}  // namespace sonoservo::hardware
