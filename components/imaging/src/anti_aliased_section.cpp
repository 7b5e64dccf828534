#include "sonoservo/imaging/anti_aliased_section.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sonoservo/imaging/image_plane.hpp"

namespace sonoservo::imaging {
namespace {

/// Pixels that may lie on the ramp: within `reach` pixels of a pixel on the other side.
cv::Mat rampBand(const cv::Mat& mask, int reach) {
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * reach + 1, 2 * reach + 1));
  cv::Mat grown, shrunk, band;
  cv::dilate(mask, grown, kernel);
  cv::erode(mask, shrunk, kernel);
  cv::compare(grown, shrunk, band, cv::CMP_NE);
  return band;
}

/// Coverage (0..255) of one pixel from the first-order in-plane distance to F = 0, or -1 if the
/// gradient vanishes or is not finite there.
int rampLevel(const ObjectField& field, const ImagePlane& plane, int col, int row, double edge_px) {
  const Eigen::Vector3d p = plane.pixel(col, row);
  const double f = field.value(p);
  const double f_col = 0.5 * (field.value(p + plane.column_step) - field.value(p - plane.column_step));
  const double f_row = 0.5 * (field.value(p + plane.row_step) - field.value(p - plane.row_step));
  const double slope = std::hypot(f_col, f_row);  // |grad F| per pixel, in the image plane
  if (!(slope > 0.0) || !std::isfinite(slope) || !std::isfinite(f)) return -1;
  const double distance_px = f / slope;
  const double coverage = std::clamp(0.5 - distance_px / edge_px, 0.0, 1.0);
  return static_cast<int>(std::lround(255.0 * coverage));
}

}  // namespace

cv::Mat antiAliasedSection(const ObjectField& field, const Pose& world_T_probe, const ImageGeometry& geometry,
                           const EdgeRampOptions& options) {
  if (!(options.edge_px > 0.0) || !std::isfinite(options.edge_px))
    throw std::invalid_argument("antiAliasedSection: edge_px must be a positive number of pixels");
  cv::Mat image = sectionMask(field, world_T_probe, geometry, options.mask);  // validates the rest
  const ImagePlane plane(world_T_probe, geometry);
  // A pixel d pixels from the boundary is at most ceil(d) + 1 pixels from one of the other sign.
  const int reach = static_cast<int>(std::ceil(options.edge_px / 2.0)) + 1;
  const cv::Mat band = rampBand(image, reach);
  for (int row = 0; row < image.rows; ++row) {
    const unsigned char* in_band = band.ptr<unsigned char>(row);
    unsigned char* out = image.ptr<unsigned char>(row);
    for (int col = 0; col < image.cols; ++col) {
      if (!in_band[col]) continue;
      const int level = rampLevel(field, plane, col, row, options.edge_px);
      if (level >= 0) out[col] = static_cast<unsigned char>(level);
    }
  }
  return image;
}

}  // namespace sonoservo::imaging
