#pragma once
// Pictures as in the thesis figures (Fig. 5.15): the image with the current contour in green and the
// desired contour in red, contours given in probe-frame metres.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"

namespace sonoservo::imaging {

struct OverlayStyle {
  int thickness = 1;
  bool mark_first_point = true;  ///< small dot on P1 (the +X ray point) to show the indexing
};

/// BGR copy of a mono8 image with the contours drawn (anti-aliased, sub-pixel). Throws InvalidImage
/// for a bad image.
cv::Mat drawContourOverlay(const cv::Mat& image, const ImageGeometry& geometry, const std::vector<Contour>& current,
                           const std::vector<Contour>& desired, const OverlayStyle& style = {});

/// Writes that picture as PNG. Throws std::runtime_error naming the path if it cannot be written.
void writeContourOverlayPng(const std::string& path, const cv::Mat& image, const ImageGeometry& geometry,
                            const std::vector<Contour>& current, const std::vector<Contour>& desired,
                            const OverlayStyle& style = {});

}  // namespace sonoservo::imaging
