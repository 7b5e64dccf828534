#pragma once
// Noise-free imaging: the section of the object as a flat object on a flat background (the thesis's
// binary simulations, METHOD 10.2: black section on white).
#include <memory>

#include "sonoservo/hardware/simulated/imager.hpp"
#include "sonoservo/imaging/object_field.hpp"
#include "sonoservo/imaging/section_mask.hpp"

namespace sonoservo::hardware::simulated {

struct BinaryImagerOptions {
  unsigned char object_level = 0;  ///< grey level of the section (0: black on white)
  unsigned char background_level = 255;
  imaging::SectionMaskOptions mask;  ///< block_px = 1 for exact per-pixel evaluation
  /// 0: hard one-pixel edges (the thesis's binary images). > 0: a linear edge ramp this many pixels
  /// wide (anti_aliased_section.hpp), from which sub-pixel segmentation recovers the boundary.
  double edge_px = 0.0;
};

class BinaryImager : public Imager {
 public:
  /// Throws std::invalid_argument for a null object, a bad geometry, equal levels.
  BinaryImager(std::shared_ptr<const imaging::ObjectField> object, const ImageGeometry& geometry,
               const BinaryImagerOptions& options = {});
  ImageGeometry geometry() const override { return geometry_; }
  cv::Mat image(const Pose& world_T_probe, std::uint64_t frame_index) override;
  std::string name() const override { return "binary"; }

 private:
  std::shared_ptr<const imaging::ObjectField> object_;
  ImageGeometry geometry_;
  BinaryImagerOptions options_;
};

}  // namespace sonoservo::hardware::simulated
