#include "sonoservo/imaging/section_mask.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "sonoservo/imaging/image_plane.hpp"

namespace sonoservo::imaging {
namespace {

constexpr unsigned char kInside = 255;

void evaluateBlock(const ObjectField& field, const ImagePlane& plane, int col0, int row0, int col1, int row1,
                   cv::Mat& mask) {
  for (int r = row0; r < row1; ++r) {
    unsigned char* out = mask.ptr<unsigned char>(r);
    Eigen::Vector3d p = plane.pixel(col0, r);
    for (int c = col0; c < col1; ++c, p += plane.column_step) out[c] = field.value(p) < 0.0 ? kInside : 0;
  }
}

}  // namespace

cv::Mat sectionMask(const ObjectField& field, const Pose& world_T_probe, const ImageGeometry& geometry,
                    const SectionMaskOptions& options) {
  geometry.validate();
  if (!world_T_probe.allFinite()) throw std::invalid_argument("sectionMask: probe pose is not finite");
  if (options.block_px < 1) throw std::invalid_argument("sectionMask: block_px must be at least 1");
  const ImagePlane plane(world_T_probe, geometry);
  cv::Mat mask(geometry.height_px, geometry.width_px, CV_8UC1);
  const int b = options.block_px;
  if (b == 1) {
    evaluateBlock(field, plane, 0, 0, geometry.width_px, geometry.height_px, mask);
    return mask;
  }
  // Block j spans columns [j*b, min((j+1)*b, n)); its corners sit at j*b and min((j+1)*b, n-1).
  auto blockCount = [b](int n) { return (n + b - 1) / b; };
  auto cornerAt = [b](int k, int n) { return std::min(k * b, n - 1); };
  const int block_cols = blockCount(geometry.width_px), block_rows = blockCount(geometry.height_px);
  cv::Mat corner(block_rows + 1, block_cols + 1, CV_8UC1);
  for (int i = 0; i <= block_rows; ++i)
    for (int j = 0; j <= block_cols; ++j)
      corner.at<unsigned char>(i, j) =
          field.value(plane.pixel(cornerAt(j, geometry.width_px), cornerAt(i, geometry.height_px))) < 0.0 ? kInside : 0;
  for (int i = 0; i < block_rows; ++i) {
    const int r0 = i * b, r1 = std::min(r0 + b, geometry.height_px);
    for (int j = 0; j < block_cols; ++j) {
      const int c0 = j * b, c1 = std::min(c0 + b, geometry.width_px);
      const unsigned char a = corner.at<unsigned char>(i, j);
      const bool uniform = a == corner.at<unsigned char>(i, j + 1) && a == corner.at<unsigned char>(i + 1, j) &&
                           a == corner.at<unsigned char>(i + 1, j + 1);
      if (uniform)
        for (int r = r0; r < r1; ++r)
          std::memset(mask.ptr<unsigned char>(r) + c0, a, static_cast<std::size_t>(c1 - c0));
      else
        evaluateBlock(field, plane, c0, r0, c1, r1, mask);
    }
  }
  return mask;
}

}  // namespace sonoservo::imaging
