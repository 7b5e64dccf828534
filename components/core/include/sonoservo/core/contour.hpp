#pragma once
// A section's boundary as seen in the image: a closed polygon in the image plane of the probe
// frame {Rs} (metres), optionally with one surface normal per vertex (METHOD 2.3, 4.1).
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace sonoservo {
inline namespace core {

/// Raised for contours the method cannot use (empty, too few points, NaN, self-intersecting).
class InvalidContour : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Contour {
  std::vector<Eigen::Vector2d> points;   ///< vertices, taken cyclically, counter-clockwise
  std::vector<Eigen::Vector3d> normals;  ///< s∇F per vertex, probe frame; empty when unknown

  std::size_t size() const { return points.size(); }
  bool hasNormals() const { return !normals.empty(); }
};

/// Signed area (positive when counter-clockwise in the (x, y) basis of {Rs}).
double signedArea(const std::vector<Eigen::Vector2d>& points);

/// Checks a contour for use by the method: at least 3 finite vertices, non-zero area, no
/// self-intersection, normals (if any) finite, one per vertex and not parallel to Z.
/// Throws InvalidContour with a message that says what is wrong. Returns the signed area.
double validateContour(const Contour& contour);

/// Returns the contour oriented counter-clockwise (reverses points and normals if needed).
Contour counterClockwise(Contour contour);

/// True when two non-adjacent edges of the closed polygon cross (O(n log n) sweep).
bool isSelfIntersecting(const std::vector<Eigen::Vector2d>& points);

}  // namespace core
}  // namespace sonoservo
