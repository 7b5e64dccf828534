#pragma once
// Segmentation of binary (or cleanly two-level) images: OpenCV contours refined to sub-pixel
// accuracy at the mid-level crossing along each vertex normal, converted to probe-frame metres and
// oriented counter-clockwise in the probe's (x, y) (METHOD 2.1, 9.2).
#include <opencv2/core.hpp>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"

namespace sonoservo::imaging {

/// Which grey level is the object. Auto: the image border is taken as background.
enum class ObjectPolarity { Auto, Dark, Bright };

struct BinarySegmentationOptions {
  int threshold = 128;  ///< object/background grey-level boundary (1..254)
  ObjectPolarity polarity = ObjectPolarity::Auto;
  double min_area_px = 20.0;  ///< smaller blobs are ignored (noise)
  bool subpixel = true;       ///< refine each vertex at the threshold crossing
  int resample_points = 0;    ///< > 0: resample at uniform polar angles about the centroid
};

struct SegmentedSection {
  Contour contour;       ///< probe frame, metres, counter-clockwise; no normals
  double area = 0.0;     ///< m^2 (from the contour)
  double quality = 0.0;  ///< in [0, 1]: fraction of vertices refined times edge contrast / 255
};

/// Every section, by decreasing area (an image without any object gives an empty vector).
/// Throws InvalidImage for an empty image, a non-mono8 image or one whose size is not the geometry's;
/// std::invalid_argument for bad options.
std::vector<SegmentedSection> segmentBinaryImage(const cv::Mat& image, const ImageGeometry& geometry,
                                                 const BinarySegmentationOptions& options = {});

/// Which polarity Auto resolves to for this image (border majority is background).
ObjectPolarity detectPolarity(const cv::Mat& image, int threshold);

}  // namespace sonoservo::imaging
