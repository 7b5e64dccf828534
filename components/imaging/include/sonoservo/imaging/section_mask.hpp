#pragma once
// The section of an object by the probe plane as a pixel mask (255 inside, 0 outside).
#include <opencv2/core.hpp>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/imaging/object_field.hpp"

namespace sonoservo::imaging {

struct SectionMaskOptions {
  /// Coarse-to-fine evaluation: F is evaluated at the corners of block_px x block_px blocks and
  /// only blocks whose corners disagree are evaluated pixel by pixel. Features thinner than a
  /// block that fall between corners are missed; 1 evaluates every pixel (exact, slower).
  int block_px = 4;
};

/// CV_8UC1 mask of the pixels whose world point is inside `field`. Throws std::invalid_argument on a
/// bad geometry, non-finite pose or block size < 1.
cv::Mat sectionMask(const ObjectField& field, const Pose& world_T_probe, const ImageGeometry& geometry,
                    const SectionMaskOptions& options = {});

}  // namespace sonoservo::imaging
