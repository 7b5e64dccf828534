#pragma once
// Geometry of a 2D ultrasound image in the probe frame {Rs}: pixel (col, row) maps to the
// image-plane point (x, y) = origin + (col * spacing_x, row * spacing_y), metres. X is lateral,
// Y axial (depth) (METHOD 1.1).
#include <Eigen/Core>
#include <string>

namespace sonoservo {
inline namespace core {

enum class ProbeKind { Linear, Convex };

struct ImageGeometry {
  int width_px = 640;
  int height_px = 480;
  double spacing_x = 1e-4;              ///< m per column (lateral)
  double spacing_y = 1e-4;              ///< m per row (axial)
  Eigen::Vector2d origin{-0.032, 0.0};  ///< probe-frame (x, y) of pixel (0, 0)'s centre
  ProbeKind kind = ProbeKind::Linear;

  double width() const { return width_px * spacing_x; }   ///< lateral extent, m
  double depth() const { return height_px * spacing_y; }  ///< axial extent, m
  Eigen::Vector2d pixelToProbe(double col, double row) const {
    return origin + Eigen::Vector2d(col * spacing_x, row * spacing_y);
  }
  Eigen::Vector2d probeToPixel(const Eigen::Vector2d& p) const {
    return {(p.x() - origin.x()) / spacing_x, (p.y() - origin.y()) / spacing_y};
  }
  /// Throws std::invalid_argument naming the bad field (non-positive size or spacing, NaN).
  void validate() const;
};

}  // namespace core
}  // namespace sonoservo
