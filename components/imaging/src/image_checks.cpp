#include "sonoservo/imaging/image_checks.hpp"

#include "sonoservo/imaging/errors.hpp"

namespace sonoservo::imaging {

void requireMono8Image(const cv::Mat& image, const ImageGeometry& geometry, const std::string& who) {
  if (image.empty()) throw InvalidImage(who + ": the image is empty");
  if (image.type() != CV_8UC1)
    throw InvalidImage(who + ": expected a mono8 (CV_8UC1) image, got OpenCV type " + std::to_string(image.type()) +
                       " with " + std::to_string(image.channels()) + " channel(s)");
  if (image.cols != geometry.width_px || image.rows != geometry.height_px)
    throw InvalidImage(who + ": image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                       " but the geometry says " + std::to_string(geometry.width_px) + "x" +
                       std::to_string(geometry.height_px));
}

}  // namespace sonoservo::imaging
