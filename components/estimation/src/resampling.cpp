#include "sonoservo/estimation/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sonoservo/estimation/image_tangent.hpp"

namespace sonoservo::estimation {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

void checkInput(const Contour& contour) {
  if (contour.points.size() < 3)
    throw InvalidContour("resampleContour: contour has " + std::to_string(contour.points.size()) +
                         " points, need at least 3 (section lost?)");
  for (std::size_t k = 0; k < contour.points.size(); ++k)
    if (!contour.points[k].allFinite())
      throw InvalidContour("resampleContour: point " + std::to_string(k) + " is not finite");
  if (contour.hasNormals()) {
    if (contour.normals.size() != contour.points.size())
      throw InvalidContour("resampleContour: " + std::to_string(contour.normals.size()) + " normals for " +
                           std::to_string(contour.points.size()) + " points");
    for (std::size_t k = 0; k < contour.normals.size(); ++k)
      if (!contour.normals[k].allFinite() || contour.normals[k].squaredNorm() == 0.0)
        throw InvalidContour("resampleContour: normal " + std::to_string(k) + " is not finite or zero");
  }
}

// Area centroid of a counter-clockwise polygon (METHOD 2.3: m10/m00, m01/m00).
Eigen::Vector2d areaCentroid(const std::vector<Eigen::Vector2d>& p, double area) {
  Eigen::Vector2d first_moment = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d& a = p[k];
    const Eigen::Vector2d& b = p[(k + 1) % p.size()];
    first_moment += cross(a, b) * (a + b);
  }
  return first_moment / (6.0 * area);
}

// Best (outermost) crossing found so far for one ray.
struct RayHit {
  double distance = -1.0;  ///< outermost crossing along the ray; < 0 while no edge crossed
  double innermost = std::numeric_limits<double>::infinity();  ///< innermost positive crossing
  std::size_t edge = 0;
  double edge_fraction = 0.0;  ///< position on the edge, 0 at its start vertex
};

// Intersects edge (a, a + e) with every ray theta_i = i * step inside the angular range it
// subtends from the centre, keeping the outermost crossing per ray.
void castEdge(const Eigen::Vector2d& centre, const Eigen::Vector2d& a, const Eigen::Vector2d& e, std::size_t edge_index,
              double step, std::vector<RayHit>& hits) {
  const Eigen::Vector2d da = a - centre, db = a + e - centre;
  const double start_angle = std::atan2(da.y(), da.x());
  const double sweep = std::atan2(cross(da, db), da.dot(db));
  const double lo = std::min(start_angle, start_angle + sweep), hi = std::max(start_angle, start_angle + sweep);
  const long count = static_cast<long>(hits.size());
  for (long j = static_cast<long>(std::ceil(lo / step - 1e-9)); j <= static_cast<long>(std::floor(hi / step + 1e-9));
       ++j) {
    const long ray = ((j % count) + count) % count;
    const double theta = step * static_cast<double>(ray);
    const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
    const double denominator = cross(u, e);
    if (std::abs(denominator) < 1e-300) continue;  // ray parallel to the edge
    const double distance = cross(da, e) / denominator;
    const double fraction = std::clamp(cross(da, u) / denominator, 0.0, 1.0);
    RayHit& hit = hits[static_cast<std::size_t>(ray)];
    if (distance > 0.0) hit.innermost = std::min(hit.innermost, distance);
    if (distance > hit.distance) {
      hit.distance = distance;
      hit.edge = edge_index;
      hit.edge_fraction = fraction;
    }
  }
}

}  // namespace

void ResamplingOptions::validate() const {
  if (point_count < 8)
    throw std::invalid_argument("resampling point_count must be >= 8, got " + std::to_string(point_count));
  if (fourier_harmonics < 1 || 2 * fourier_harmonics >= point_count)
    throw std::invalid_argument("resampling fourier_harmonics must be in [1, point_count/2), got " +
                                std::to_string(fourier_harmonics));
  if (!(star_shape_tolerance >= 0.0) || !std::isfinite(star_shape_tolerance))
    throw std::invalid_argument("resampling star_shape_tolerance must be finite and >= 0");
}

ResampledContour resampleContour(const Contour& input, const ResamplingOptions& options) {
  options.validate();
  checkInput(input);
  const double area = signedArea(input.points);
  if (!(std::abs(area) > 0.0) || !std::isfinite(area)) throw InvalidContour("resampleContour: contour has zero area");
  const Contour contour = area > 0.0 ? input : counterClockwise(input);
  const std::vector<Eigen::Vector2d>& p = contour.points;

  ResampledContour out;
  out.centroid = areaCentroid(p, std::abs(area));
  const std::size_t count = static_cast<std::size_t>(options.point_count);
  const double step = 2.0 * M_PI / static_cast<double>(count);
  std::vector<RayHit> hits(count);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d& a = p[k];
    const Eigen::Vector2d e = p[(k + 1) % p.size()] - a;
    castEdge(out.centroid, a, e, k, step, hits);
  }

  out.points.resize(count);
  if (contour.hasNormals()) out.normals.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const RayHit& hit = hits[i];
    if (hit.distance <= 0.0)
      throw InvalidContour("resampleContour: ray " + std::to_string(i) +
                           " from the centroid misses the contour (centroid outside the section)");
    if (hit.distance - hit.innermost > options.star_shape_tolerance) out.star_shaped = false;
    const double theta = step * static_cast<double>(i);
    out.points[i] = out.centroid + hit.distance * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    if (contour.hasNormals()) {  // linear along the edge, renormalised
      const Eigen::Vector3d na = contour.normals[hit.edge].normalized();
      const Eigen::Vector3d nb = contour.normals[(hit.edge + 1) % p.size()].normalized();
      out.normals[i] = ((1.0 - hit.edge_fraction) * na + hit.edge_fraction * nb).normalized();
    }
  }

  const bool need_fourier = options.tangent_source == TangentSource::FourierSmoothed || options.smooth_points;
  if (need_fourier) {
    FourierContour smooth = fourierSmoothedContour(out.points, out.centroid, options.fourier_harmonics);
    if (options.smooth_points) out.points = smooth.points;
    out.tangents = options.tangent_source == TangentSource::FourierSmoothed ? smooth.tangents
                                                                            : centralDifferenceTangents(out.points);
  } else {
    out.tangents = centralDifferenceTangents(out.points);
  }
  return out;
}

}  // namespace sonoservo::estimation
