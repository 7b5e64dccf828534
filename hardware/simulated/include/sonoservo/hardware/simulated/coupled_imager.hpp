#pragma once
// Acoustic coupling of a simulated probe in contact with the body (contact_model.hpp): the image
// of another imager where the probe couples, `silent_level` elsewhere. A pixel is imaged when the
// element of its column (a linear probe: the face point at the pixel's x) touches the skin and the
// pixel itself lies in the tissue; out of contact the whole image is silent.
#include <memory>

#include "sonoservo/hardware/simulated/contact_model.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"

namespace sonoservo::hardware::simulated {

class CoupledImager : public Imager {
 public:
  /// `silent_level`: grey level of what is not imaged (0, black, for B-mode: no echo; the
  /// background level for binary images: no object). Throws std::invalid_argument for a null imager.
  CoupledImager(std::unique_ptr<Imager> inner, const config::ContactSettings& contact, unsigned char silent_level);

  ImageGeometry geometry() const override { return inner_->geometry(); }
  cv::Mat image(const Pose& world_T_probe, std::uint64_t frame_index) override;
  std::string name() const override { return inner_->name(); }

  /// True when the probe-frame image point (x, y) is imaged at world_T_probe.
  bool imaged(const Pose& world_T_probe, const Eigen::Vector2d& point) const;

 private:
  std::unique_ptr<Imager> inner_;
  ContactModel contact_;
  unsigned char silent_level_;
};

}  // namespace sonoservo::hardware::simulated
