#include "sonoservo/imaging/binary_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sonoservo/imaging/image_checks.hpp"
#include "sonoservo/imaging/polar_resampling.hpp"

namespace sonoservo::imaging {
namespace {

/// Bilinear sample with clamping at the border (pixel centres at integer coordinates).
float bilinear(const cv::Mat& image, double col, double row) {
  col = std::clamp(col, 0.0, image.cols - 1.0);
  row = std::clamp(row, 0.0, image.rows - 1.0);
  const int c = std::min(static_cast<int>(col), image.cols - 2 < 0 ? 0 : image.cols - 2);
  const int r = std::min(static_cast<int>(row), image.rows - 2 < 0 ? 0 : image.rows - 2);
  const int c1 = std::min(c + 1, image.cols - 1), r1 = std::min(r + 1, image.rows - 1);
  const float fc = static_cast<float>(col - c), fr = static_cast<float>(row - r);
  const float top = image.at<float>(r, c) + (image.at<float>(r, c1) - image.at<float>(r, c)) * fc;
  const float bottom = image.at<float>(r1, c) + (image.at<float>(r1, c1) - image.at<float>(r1, c)) * fc;
  return top + (bottom - top) * fr;
}

struct Refinement {
  cv::Point2d point;
  bool refined = false;
  double contrast = 0.0;  ///< object-side minus background-side level, 0..1
};

/// Moves a boundary-pixel centre to where the object indicator crosses 0.5 along the local normal.
Refinement refineVertex(const cv::Mat& object_level, const std::vector<cv::Point>& ring, std::size_t i) {
  const std::size_t n = ring.size();
  const cv::Point2d p(ring[i]);
  const cv::Point2d d = cv::Point2d(ring[(i + 2) % n]) - cv::Point2d(ring[(i + n - 2) % n]);
  Refinement out{p, false, 0.0};
  const double length = std::hypot(d.x, d.y);
  if (length < 1e-9) return out;
  cv::Point2d normal(d.y / length, -d.x / length);
  // Orient the normal from object to background by looking at both sides.
  if (bilinear(object_level, p.x + normal.x, p.y + normal.y) > bilinear(object_level, p.x - normal.x, p.y - normal.y))
    normal = -normal;
  out.contrast = bilinear(object_level, p.x - 1.5 * normal.x, p.y - 1.5 * normal.y) -
                 bilinear(object_level, p.x + 1.5 * normal.x, p.y + 1.5 * normal.y);
  constexpr double kStep = 0.125;
  double previous_t = -1.5;
  float previous = bilinear(object_level, p.x + previous_t * normal.x, p.y + previous_t * normal.y);
  for (double t = previous_t + kStep; t <= 2.0 + 1e-9; t += kStep) {
    const float value = bilinear(object_level, p.x + t * normal.x, p.y + t * normal.y);
    if (previous >= 0.5F && value < 0.5F) {
      const double crossing = previous_t + kStep * (previous - 0.5) / (previous - value);
      out.point = p + crossing * normal;
      out.refined = true;
      return out;
    }
    previous = value;
    previous_t = t;
  }
  return out;
}

double signedAreaOf(const std::vector<Eigen::Vector2d>& points) {
  double twice = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % points.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

SegmentedSection toSection(const cv::Mat& object_level, const std::vector<cv::Point>& ring,
                           const ImageGeometry& geometry, const BinarySegmentationOptions& options) {
  SegmentedSection section;
  std::size_t refined = 0;
  double contrast = 0.0;
  section.contour.points.reserve(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Refinement r =
        options.subpixel ? refineVertex(object_level, ring, i) : Refinement{cv::Point2d(ring[i]), true, 1.0};
    refined += r.refined ? 1 : 0;
    contrast += std::clamp(r.contrast, 0.0, 1.0);
    section.contour.points.push_back(geometry.pixelToProbe(r.point.x, r.point.y));
  }
  // Image rows grow with +Y, columns with +X: the pixel grid is not mirrored, but check the sign.
  if (signedAreaOf(section.contour.points) < 0.0)
    std::reverse(section.contour.points.begin(), section.contour.points.end());
  if (options.resample_points > 0)
    section.contour.points =
        resamplePolar(section.contour.points, polygonCentroid(section.contour.points), options.resample_points);
  section.area = signedAreaOf(section.contour.points);
  section.quality = (static_cast<double>(refined) / ring.size()) * (contrast / ring.size());
  return section;
}

}  // namespace

ObjectPolarity detectPolarity(const cv::Mat& image, int threshold) {
  std::size_t bright = 0, total = 0;
  auto count = [&](const cv::Mat& line) {
    for (int i = 0; i < static_cast<int>(line.total()); ++i) bright += line.at<unsigned char>(i) >= threshold ? 1 : 0;
    total += line.total();
  };
  count(image.row(0).clone());
  count(image.row(image.rows - 1).clone());
  count(image.col(0).clone());
  count(image.col(image.cols - 1).clone());
  return 2 * bright >= total ? ObjectPolarity::Dark : ObjectPolarity::Bright;
}

std::vector<SegmentedSection> segmentBinaryImage(const cv::Mat& image, const ImageGeometry& geometry,
                                                 const BinarySegmentationOptions& options) {
  requireMono8Image(image, geometry, "binary segmentation");
  if (options.threshold < 1 || options.threshold > 254)
    throw std::invalid_argument("binary segmentation: threshold must be in 1..254");
  if (options.resample_points != 0 && options.resample_points < 3)
    throw std::invalid_argument("binary segmentation: resample_points must be 0 or at least 3");
  const ObjectPolarity polarity =
      options.polarity == ObjectPolarity::Auto ? detectPolarity(image, options.threshold) : options.polarity;
  // Object level in [0, 1] with the threshold mapped to 0.5, so the crossing search is polarity-free.
  cv::Mat grey, object_level;
  image.convertTo(grey, CV_32F);
  const double t = options.threshold - 0.5;
  if (polarity == ObjectPolarity::Dark)
    object_level = 0.5 + (t - grey) / (2.0 * std::max(t, 255.0 - t));
  else
    object_level = 0.5 + (grey - t) / (2.0 * std::max(t, 255.0 - t));
  cv::Mat mask;
  cv::compare(object_level, 0.5, mask, cv::CMP_GE);
  std::vector<std::vector<cv::Point>> rings;
  cv::findContours(mask, rings, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<SegmentedSection> sections;
  for (const auto& ring : rings) {
    if (ring.size() < 5 || cv::contourArea(ring) < options.min_area_px) continue;
    sections.push_back(toSection(object_level, ring, geometry, options));
  }
  std::sort(sections.begin(), sections.end(), [](const auto& a, const auto& b) { return a.area > b.area; });
  return sections;
}

}  // namespace sonoservo::imaging
