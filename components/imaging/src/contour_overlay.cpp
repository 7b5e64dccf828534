#include "sonoservo/imaging/contour_overlay.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sonoservo/imaging/image_checks.hpp"

namespace sonoservo::imaging {
namespace {

constexpr int kShift = 4;  // sub-pixel drawing: coordinates in 1/16 pixel
const cv::Scalar kGreen(0, 200, 0), kRed(0, 0, 255);

std::vector<cv::Point> toFixedPoint(const Contour& contour, const ImageGeometry& geometry) {
  std::vector<cv::Point> points;
  points.reserve(contour.points.size());
  for (const auto& p : contour.points) {
    if (!p.allFinite()) throw std::invalid_argument("contour overlay: a contour point is not finite");
    const Eigen::Vector2d px = geometry.probeToPixel(p) * (1 << kShift);
    points.emplace_back(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
  }
  return points;
}

void drawContours(cv::Mat& canvas, const std::vector<Contour>& contours, const ImageGeometry& geometry,
                  const cv::Scalar& colour, const OverlayStyle& style) {
  for (const auto& contour : contours) {
    if (contour.points.empty()) continue;
    const auto points = toFixedPoint(contour, geometry);
    cv::polylines(canvas, points, true, colour, style.thickness, cv::LINE_AA, kShift);
    if (style.mark_first_point)
      cv::circle(canvas, points.front(), 3 << kShift, colour, cv::FILLED, cv::LINE_AA, kShift);
  }
}

}  // namespace

cv::Mat drawContourOverlay(const cv::Mat& image, const ImageGeometry& geometry, const std::vector<Contour>& current,
                           const std::vector<Contour>& desired, const OverlayStyle& style) {
  requireMono8Image(image, geometry, "contour overlay");
  cv::Mat canvas;
  cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
  drawContours(canvas, desired, geometry, kRed, style);  // desired first: the current one stays visible on top
  drawContours(canvas, current, geometry, kGreen, style);
  return canvas;
}

void writeContourOverlayPng(const std::string& path, const cv::Mat& image, const ImageGeometry& geometry,
                            const std::vector<Contour>& current, const std::vector<Contour>& desired,
                            const OverlayStyle& style) {
  const cv::Mat canvas = drawContourOverlay(image, geometry, current, desired, style);
  bool written = false;
  try {
    written = cv::imwrite(path, canvas);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("contour overlay: cannot write '" + path + "': " + e.what());
  }
  if (!written) throw std::runtime_error("contour overlay: cannot write '" + path + "'");
}

}  // namespace sonoservo::imaging
