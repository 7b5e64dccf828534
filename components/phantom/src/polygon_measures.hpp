#pragma once
// Area and centroid of a closed polygon (METHOD 2.3: m00, m10, m01 of the vertex list).
#include <Eigen/Core>
#include <vector>

namespace sonoservo::phantom::detail {

struct AreaCentroid {
  double area;  ///< signed, positive when counter-clockwise
  Eigen::Vector2d centroid;
};

inline AreaCentroid polygonAreaCentroid(const std::vector<Eigen::Vector2d>& points) {
  double twice_area = 0.0;
  Eigen::Vector2d six_first_moment = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d& p = points[k];
    const Eigen::Vector2d& q = points[(k + 1) % points.size()];
    const double c = p.x() * q.y() - q.x() * p.y();
    twice_area += c;
    six_first_moment += c * (p + q);
  }
  const double area = 0.5 * twice_area;
  return {area, six_first_moment / (6.0 * area)};
}

/// Crossing-number test: is p inside the closed polygon (either orientation)?
inline bool polygonContains(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t k = 0, j = points.size() - 1; k < points.size(); j = k++) {
    const Eigen::Vector2d& a = points[k];
    const Eigen::Vector2d& b = points[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace sonoservo::phantom::detail
