// Shared by the simulator's binary sensor and the graph's segmentation component.
#include "sonoservo/imaging/arc_length_resampling.hpp"

#include <limits>

namespace sonoservo::imaging {

std::vector<Eigen::Vector2d> resampleArcLength(const std::vector<Eigen::Vector2d>& polygon, int count) {
  const std::size_t n = polygon.size();
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = polygon[i], &b = polygon[(i + 1) % n];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area2 += cross;
    centroid += cross * (a + b);
  }
  centroid /= 3.0 * area2;
  // Start: the edge crossed by the +X ray farthest from the centroid.
  std::size_t start_edge = 0;
  double start_t = 0, best_x = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = polygon[i], &b = polygon[(i + 1) % n];
    if ((a.y() > centroid.y()) == (b.y() > centroid.y())) continue;
    const double t = (centroid.y() - a.y()) / (b.y() - a.y());
    const double x = a.x() + t * (b.x() - a.x());
    if (x > centroid.x() && x > best_x) best_x = x, start_edge = i, start_t = t;
  }
  // The polygon from the start point around to it again, then equal steps along it.
  std::vector<Eigen::Vector2d> ring;
  ring.push_back(polygon[start_edge] + start_t * (polygon[(start_edge + 1) % n] - polygon[start_edge]));
  for (std::size_t k = 1; k <= n; ++k) ring.push_back(polygon[(start_edge + k) % n]);
  ring.push_back(ring.front());
  std::vector<double> length(ring.size(), 0.0);
  for (std::size_t i = 1; i < ring.size(); ++i) length[i] = length[i - 1] + (ring[i] - ring[i - 1]).norm();
  std::vector<Eigen::Vector2d> out;
  out.reserve(count);
  std::size_t seg = 1;
  for (int k = 0; k < count; ++k) {
    const double s = length.back() * k / count;
    while (seg + 1 < ring.size() && length[seg] < s) ++seg;
    const double span = length[seg] - length[seg - 1];
    const double t = span > 0 ? (s - length[seg - 1]) / span : 0.0;
    out.push_back(ring[seg - 1] + t * (ring[seg] - ring[seg - 1]));
  }
  return out;
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool touchesImageBorder(const std::vector<Eigen::Vector2d>& points, const ImageGeometry& g) {
  for (const auto& p : points) {
    const Eigen::Vector2d px = g.probeToPixel(p);
    if (px.x() < 1.0 || px.y() < 1.0 || px.x() > g.width_px - 2.0 || px.y() > g.height_px - 2.0) return true;
  }
  return false;
}

}  // namespace sonoservo::imaging
