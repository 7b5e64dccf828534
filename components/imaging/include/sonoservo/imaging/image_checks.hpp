#pragma once
// Shared checks of incoming images against the geometry they are claimed to have.
#include <opencv2/core.hpp>
#include <string>

#include "sonoservo/core/image_geometry.hpp"

namespace sonoservo::imaging {

/// Throws InvalidImage naming the problem unless `image` is a non-empty CV_8UC1 (mono8) image of
/// exactly geometry.width_px x geometry.height_px. `who` prefixes the message.
void requireMono8Image(const cv::Mat& image, const ImageGeometry& geometry, const std::string& who);

}  // namespace sonoservo::imaging
