#include "grid_slicer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "corners.hpp"
#include "polygon_measures.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom::detail {
namespace {

/// Rotates the closed outline so that it starts where the +X ray from the centroid leaves it last
/// (the outermost crossing), inserting that crossing point as the first vertex.
void startOnPositiveXRay(std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& centroid) {
  std::size_t best = 0;
  double best_x = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Eigen::Vector2d& a = outline[k];
    const Eigen::Vector2d& b = outline[(k + 1) % outline.size()];
    if ((a.y() - centroid.y()) * (b.y() - centroid.y()) > 0.0 || a.y() == b.y()) continue;
    const double x = a.x() + (centroid.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    if (x > centroid.x() && x > best_x) best_x = x, best = k;
  }
  if (best_x == -std::numeric_limits<double>::infinity()) return;  // degenerate outline: keep its start
  std::rotate(outline.begin(), outline.begin() + (best + 1) % outline.size(), outline.end());
  outline.insert(outline.begin(), Eigen::Vector2d(best_x, centroid.y()));
}

std::vector<Eigen::Vector2d> resampleByArcLength(const std::vector<Eigen::Vector2d>& closed, int points) {
  std::vector<double> cumulative(closed.size() + 1, 0.0);
  for (std::size_t k = 0; k < closed.size(); ++k) {
    cumulative[k + 1] = cumulative[k] + (closed[(k + 1) % closed.size()] - closed[k]).norm();
  }
  const double total = cumulative.back();
  std::vector<Eigen::Vector2d> samples;
  std::size_t edge = 0;
  for (int i = 0; i < points; ++i) {
    const double s = total * i / points;
    while (edge + 1 < closed.size() && cumulative[edge + 1] <= s) ++edge;
    const double length = cumulative[edge + 1] - cumulative[edge];
    const double w = length > 0.0 ? (s - cumulative[edge]) / length : 0.0;
    samples.push_back((1.0 - w) * closed[edge] + w * closed[(edge + 1) % closed.size()]);
  }
  return samples;
}

/// True when q is inside none of the union's shapes other than `except` (q then lies on the union's
/// boundary if it is on the surface of `except`).
bool outsideOthers(const PlaneUnion& field, const Eigen::Vector2d& q, std::size_t except, std::size_t also_except,
                   double tolerance) {
  for (std::size_t k = 0; k < field.shapes.size(); ++k) {
    if (k != except && k != also_except && field.shapes[k]->value(q) < -tolerance) return false;
  }
  return true;
}

/// Newton on the two equations F_a = F_b = 0: the corner where two surfaces meet in the plane.
std::optional<Eigen::Vector2d> cornerNear(const ShapeInPlane& a, const ShapeInPlane& b, Eigen::Vector2d p,
                                          double max_step) {
  for (int i = 0; i < 30; ++i) {
    Eigen::Vector2d ga, gb;
    const Eigen::Vector2d f(a.valueAndPlaneGradient(p, ga), b.valueAndPlaneGradient(p, gb));
    Eigen::Matrix2d jacobian;
    jacobian << ga.transpose(), gb.transpose();
    if (std::abs(jacobian.determinant()) < 1e-12 * ga.squaredNorm() * gb.squaredNorm()) return std::nullopt;
    Eigen::Vector2d step = jacobian.inverse() * f;
    if (step.norm() > max_step) step *= max_step / step.norm();
    p -= step;
    if (step.norm() < 1e-15 * max_step) break;
  }
  const bool converged = std::abs(a.value(p)) < 1e-12 && std::abs(b.value(p)) < 1e-12;
  return converged ? std::optional(p) : std::nullopt;
}

/// The nearest point to p on the union's boundary, assuming one lies within `reach`: the nearest of
/// (a) p projected onto each shape's surface, kept if no other shape contains it, and (b) the
/// corners where two surfaces meet (concave corners of the union, where (a) fails). Newton on the
/// union's F itself would bounce between owners there.
Eigen::Vector2d nearestBoundaryPoint(const PlaneUnion& field, const Eigen::Vector2d& p, double reach) {
  constexpr double kOnSurface = 1e-12;
  std::optional<Eigen::Vector2d> best;
  auto consider = [&](const Eigen::Vector2d& q) {
    if ((q - p).norm() <= reach && (!best || (q - p).norm() < (*best - p).norm())) best = q;
  };
  for (std::size_t k = 0; k < field.shapes.size(); ++k) {
    const Eigen::Vector2d q = projectOntoBoundary(*field.shapes[k], p, 0.25 * reach, 30);
    if (std::abs(field.shapes[k]->value(q)) < kOnSurface && outsideOthers(field, q, k, k, kOnSurface)) consider(q);
  }
  for (std::size_t a = 0; a < field.shapes.size(); ++a) {
    for (std::size_t b = a + 1; b < field.shapes.size(); ++b) {
      if (const auto corner = cornerNear(*field.shapes[a], *field.shapes[b], p, 0.25 * reach)) {
        if (outsideOthers(field, *corner, a, b, kOnSurface)) consider(*corner);
      }
    }
  }
  return best ? *best : projectOntoBoundary(field, p, 0.25 * reach);
}

/// Where the line through p along `direction` meets the boundary nearest to p (searching both ways
/// in steps of reach/16). Moving every point of a polyline along its own normal keeps the points in
/// order, even round sharp corners, which nearest-point projection does not.
std::optional<Eigen::Vector2d> boundaryAlongLine(const PlaneUnion& field, const Eigen::Vector2d& p,
                                                 const Eigen::Vector2d& direction, double reach) {
  const double f0 = field.value(p);
  if (f0 == 0.0) return p;
  const double step = reach / 16.0;
  for (int k = 1; k <= 16; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector2d u = sign * direction;
      if ((field.value(p + k * step * u) < 0.0) != (f0 < 0.0)) {
        const double near = (k - 1) * step, far = k * step;
        const double t = f0 < 0.0 ? rayRoot(field, p, u, near, far) : rayRoot(field, p, u, far, near);
        return p + t * u;
      }
    }
  }
  return std::nullopt;
}

/// Moves each vertex of a closed polyline onto the boundary along the polyline's local normal.
std::vector<Eigen::Vector2d> projectAlongNormals(const PlaneUnion& field, const std::vector<Eigen::Vector2d>& polyline,
                                                 double reach) {
  std::vector<Eigen::Vector2d> projected;
  const std::size_t n = polyline.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d tangent = polyline[(k + 1) % n] - polyline[(k + n - 1) % n];
    const auto on_line =
        tangent.norm() > 0.0
            ? boundaryAlongLine(field, polyline[k], Eigen::Vector2d(-tangent.y(), tangent.x()).normalized(), reach)
            : std::nullopt;
    projected.push_back(on_line ? *on_line : nearestBoundaryPoint(field, polyline[k], reach));
  }
  return projected;
}

/// Drops vertices that coincide with their predecessor (several grid points can land on one corner).
void removeRepeatedVertices(std::vector<Eigen::Vector2d>& outline, double tolerance) {
  std::vector<Eigen::Vector2d> kept;
  for (const auto& p : outline) {
    if (kept.empty() || (p - kept.back()).norm() > tolerance) kept.push_back(p);
  }
  while (kept.size() > 1 && (kept.front() - kept.back()).norm() <= tolerance) kept.pop_back();
  outline = std::move(kept);
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> traceOutlines(const PlaneUnion& field, const Box2& box, int resolution) {
  const double step = box.longestSide() / resolution;
  const int columns = static_cast<int>(std::ceil((box.high.x() - box.low.x()) / step)) + 3;
  const int rows = static_cast<int>(std::ceil((box.high.y() - box.low.y()) / step)) + 3;
  // One empty cell of margin all round, so outlines never touch the image border.
  const Eigen::Vector2d origin = box.low - Eigen::Vector2d::Constant(step);
  cv::Mat inside(rows, columns, CV_8UC1, cv::Scalar(0));
  for (int row = 1; row + 1 < rows; ++row) {
    for (int col = 1; col + 1 < columns; ++col) {
      if (field.value(origin + step * Eigen::Vector2d(col, row)) < 0.0) inside.at<unsigned char>(row, col) = 255;
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(inside, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  std::vector<std::vector<Eigen::Vector2d>> outlines;
  for (std::size_t k = 0; k < contours.size(); ++k) {
    if (hierarchy[k][3] >= 0) {
      // A hole of a few cells is the grid sealing off the tip of a narrow notch (8-connected
      // inside, 4-connected outside), not a hole of the section: the outer outline still follows it.
      constexpr double kArtefactCells = 8.0;
      if (cv::contourArea(contours[k]) < kArtefactCells) continue;
      throw UnsupportedSection("slice: a section has a hole, which a single contour cannot describe");
    }
    std::vector<Eigen::Vector2d> outline;
    for (const cv::Point& pixel : contours[k]) outline.push_back(origin + step * Eigen::Vector2d(pixel.x, pixel.y));
    if (outline.size() >= 3) outlines.push_back(std::move(outline));
  }
  return outlines;
}

SectionSamples resampleOutline(const PlaneUnion& field, std::vector<Eigen::Vector2d> outline, int points,
                               double grid_step) {
  // Grid outline points lie within about one cell of the boundary.
  const double reach = 3.0 * grid_step;
  outline = projectAlongNormals(field, outline, reach);
  removeRepeatedVertices(outline, 1e-9 * grid_step);
  AreaCentroid measures = polygonAreaCentroid(outline);
  if (measures.area < 0.0) std::reverse(outline.begin(), outline.end());
  startOnPositiveXRay(outline, measures.centroid);
  SectionSamples samples;
  samples.points = projectAlongNormals(field, resampleByArcLength(outline, points), reach);
  // Between two samples, the boundary is traced across the chord, along the chord's normal.
  const std::vector<Eigen::Vector2d> sampled = samples.points;
  auto chord_of = [&](std::size_t k) -> Eigen::Vector2d { return sampled[(k + 1) % sampled.size()] - sampled[k]; };
  auto across_chord = [&](std::size_t k, double s) -> std::optional<Eigen::Vector2d> {
    const Eigen::Vector2d chord = chord_of(k);
    if (!(chord.norm() > 0.0)) return std::nullopt;
    return boundaryAlongLine(field, sampled[k] + s * chord, Eigen::Vector2d(-chord.y(), chord.x()).normalized(), reach);
  };
  auto fraction_along_chord = [&](std::size_t k, const Eigen::Vector2d& p) {
    const Eigen::Vector2d chord = chord_of(k);
    return chord.squaredNorm() > 0.0 ? (p - sampled[k]).dot(chord) / chord.squaredNorm() : 0.5;
  };
  attachOwnersAndCorners(field, samples, {across_chord, fraction_along_chord});
  return samples;
}

}  // namespace sonoservo::phantom::detail
