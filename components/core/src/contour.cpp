#include "sonoservo/core/contour.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace sonoservo {
inline namespace core {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Proper or touching intersection of segments [p1,p2] and [q1,q2].
bool segmentsIntersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                       const Eigen::Vector2d& q2) {
  const double d1 = cross(p2 - p1, q1 - p1), d2 = cross(p2 - p1, q2 - p1);
  const double d3 = cross(q2 - q1, p1 - q1), d4 = cross(q2 - q1, p2 - q1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto onSegment = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p, double d) {
    return d == 0 && std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
  };
  return onSegment(p1, p2, q1, d1) || onSegment(p1, p2, q2, d2) || onSegment(q1, q2, p1, d3) ||
         onSegment(q1, q2, p2, d4);
}

// O(n) sufficient test for simplicity: a polygon whose vertices turn strictly counter-clockwise
// (or strictly clockwise) around a point c, winding around it exactly once, is star-shaped about
// c and therefore simple. Sections seen by the probe almost always pass it; the sweep handles the rest.
bool isStarShapedAbout(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& c) {
  const std::size_t n = points.size();
  int sign = 0, crossings = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = points[k] - c, b = points[k + 1 == n ? 0 : k + 1] - c;
    if (a == b) continue;  // a duplicated vertex (a corner carrying two normals) is no edge
    const double turn = cross(a, b);
    const int s = turn > 0 ? 1 : (turn < 0 ? -1 : 0);
    if (s == 0 || (sign != 0 && s != sign)) return false;
    sign = s;
    // Crossings of the ray {x > 0, y = 0} from c.
    if ((a.y() < 0) != (b.y() < 0)) {
      const double x_at_axis = a.x() - a.y() * (b.x() - a.x()) / (b.y() - a.y());
      if (x_at_axis > 0) ++crossings;
    }
  }
  return crossings == 1;
}

}  // namespace

double signedArea(const std::vector<Eigen::Vector2d>& points) {
  const std::size_t n = points.size();
  double twice = 0.0;
  for (std::size_t k = 0; k < n; ++k) twice += cross(points[k], points[(k + 1) % n]);  // METHOD 2.3, c_k
  return 0.5 * twice;
}

// Consecutive duplicate vertices (zero-length edges) are allowed: the slicer emits each corner of a
// union's section twice, once with each side's normal (METHOD 4.1 trapezoid weights then stay exact).
std::vector<Eigen::Vector2d> withoutRepeats(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& p : points)
    if (out.empty() || p != out.back()) out.push_back(p);
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

bool isSelfIntersecting(const std::vector<Eigen::Vector2d>& input) {
  // Sweep over edges sorted by min x; only edges whose x-ranges overlap are tested. Contours are
  // smooth-ish so the active set stays small and this is close to O(n log n) in practice.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : input) mean += p;
  if (input.size() >= 4 && isStarShapedAbout(input, mean / static_cast<double>(input.size()))) return false;
  const std::vector<Eigen::Vector2d> points = withoutRepeats(input);
  const std::size_t n = points.size();
  if (n < 4) return false;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto minX = [&](std::size_t e) { return std::min(points[e].x(), points[(e + 1) % n].x()); };
  auto maxX = [&](std::size_t e) { return std::max(points[e].x(), points[(e + 1) % n].x()); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return minX(a) < minX(b); });
  std::vector<std::size_t> active;
  for (std::size_t e : order) {
    const double x0 = minX(e);
    active.erase(std::remove_if(active.begin(), active.end(), [&](std::size_t a) { return maxX(a) < x0; }),
                 active.end());
    for (std::size_t a : active) {
      const bool adjacent = (a + 1) % n == e || (e + 1) % n == a;
      if (adjacent) continue;
      if (segmentsIntersect(points[e], points[(e + 1) % n], points[a], points[(a + 1) % n])) return true;
    }
    active.push_back(e);
  }
  return false;
}

double validateContour(const Contour& contour) {
  const std::size_t n = contour.points.size();
  if (n == 0) throw InvalidContour("contour is empty");
  if (n < 3) throw InvalidContour("contour has " + std::to_string(n) + " points; at least 3 are needed");
  for (std::size_t k = 0; k < n; ++k)
    if (!contour.points[k].allFinite()) throw InvalidContour("contour point " + std::to_string(k) + " is not finite");
  if (contour.hasNormals()) {
    if (contour.normals.size() != n)
      throw InvalidContour("contour has " + std::to_string(n) + " points but " +
                           std::to_string(contour.normals.size()) + " normals");
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d& f = contour.normals[k];
      if (!f.allFinite()) throw InvalidContour("normal " + std::to_string(k) + " is not finite");
      // METHOD 3.3: K is singular when the normal is parallel to Z (plane tangent to the surface).
      const double in_plane = f.x() * f.x() + f.y() * f.y();
      if (!(in_plane > 1e-24 * f.squaredNorm()))
        throw InvalidContour("normal " + std::to_string(k) +
                             " is parallel to the probe Z axis (plane tangent to the surface)");
    }
  }
  if (isSelfIntersecting(contour.points)) throw InvalidContour("contour is self-intersecting");
  const double area = signedArea(contour.points);
  if (!(std::abs(area) > 0.0)) throw InvalidContour("contour has zero area");
  return area;
}

Contour counterClockwise(Contour contour) {
  if (signedArea(contour.points) < 0.0) {
    std::reverse(contour.points.begin(), contour.points.end());
    std::reverse(contour.normals.begin(), contour.normals.end());
  }
  return contour;
}

}  // namespace core
}  // namespace sonoservo
