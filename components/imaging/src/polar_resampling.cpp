#include "sonoservo/imaging/polar_resampling.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo::imaging {

Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& polygon) {
  double twice_area = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    twice_area += cross;
    moment += cross * (a + b);
  }
  if (polygon.size() < 3 || std::abs(twice_area) < 1e-30)
    throw std::invalid_argument("polygonCentroid: degenerate polygon (fewer than 3 points or zero area)");
  return moment / (3.0 * twice_area);
}

std::vector<Eigen::Vector2d> resamplePolar(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& centre,
                                           int count) {
  if (count < 3) throw std::invalid_argument("resamplePolar: need at least 3 output points");
  if (polygon.size() < 3) throw std::invalid_argument("resamplePolar: polygon has fewer than 3 points");
  std::vector<Eigen::Vector2d> out(count);
  for (int j = 0; j < count; ++j) {
    const double theta = 2.0 * M_PI * j / count;
    const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
    double best = -1.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      // Solve centre + t u = a + s (b - a), t > 0, s in [0, 1].
      const Eigen::Vector2d a = polygon[i] - centre, e = polygon[(i + 1) % polygon.size()] - polygon[i];
      const double denom = u.x() * e.y() - u.y() * e.x();
      if (std::abs(denom) < 1e-300) continue;
      const double t = (a.x() * e.y() - a.y() * e.x()) / denom;
      const double s = (a.x() * u.y() - a.y() * u.x()) / denom;
      if (t > 0.0 && s >= 0.0 && s <= 1.0) best = std::max(best, t);
    }
    if (best < 0.0)
      throw std::invalid_argument("resamplePolar: a ray from the centre misses the polygon (centre outside it)");
    out[j] = centre + best * u;
  }
  return out;
}

}  // namespace sonoservo::imaging
