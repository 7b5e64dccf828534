#pragma once
// The section of an object as an image with a linear edge ramp instead of a one-pixel step.
//
// A hard mask moves in whole pixels: the boundary that sub-pixel segmentation recovers from it is
// quantised to the pixel grid (0.16 mm pixels leave |s - s*| around 1e-5 in the graph's
// model-free runs). A real probe's point-spread function blurs edges; a linear ramp in the
// in-plane distance to the boundary is the simplest such blur that bilinear interpolation
// inverts exactly, so the 50 % crossing lands on the section boundary to about 0.01 pixel.
#include <opencv2/core.hpp>

#include "sonoservo/imaging/object_field.hpp"
#include "sonoservo/imaging/section_mask.hpp"

namespace sonoservo::imaging {

struct EdgeRampOptions {
  /// Width of the ramp (pixels), centred on the boundary. >= 2 sqrt(2) keeps every bilinear cell
  /// around a crossing on the ramp (none of its corners clipped), which makes the crossing exact.
  double edge_px = 3.0;
  SectionMaskOptions mask;  ///< how the hard mask that locates the boundary is evaluated
};

/// CV_8UC1 coverage image: 255 at least edge_px/2 inside the boundary, 0 at least edge_px/2
/// outside, 255 * (1/2 - d / edge_px) in between, with d the signed in-plane distance (pixels,
/// positive outside) to first order: F / |grad F| with the gradient by central differences over
/// one pixel. Pixels where the gradient vanishes keep the hard mask's value. Throws
/// std::invalid_argument on a bad geometry, non-finite pose or edge_px <= 0.
cv::Mat antiAliasedSection(const ObjectField& field, const Pose& world_T_probe, const ImageGeometry& geometry,
                           const EdgeRampOptions& options = {});

}  // namespace sonoservo::imaging
