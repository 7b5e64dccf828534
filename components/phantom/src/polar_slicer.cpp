#include "polar_slicer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "polygon_measures.hpp"

namespace sonoservo::phantom::detail {
namespace {

/// Unit ray directions at θ_i = 2π i / L (METHOD 9.2), cached: every cast of a slice reuses them.
const Eigen::Vector2d& rayDirection(int index, int points) {
  thread_local std::vector<Eigen::Vector2d> directions;
  if (static_cast<int>(directions.size()) != points) {
    directions.resize(points);
    for (int i = 0; i < points; ++i) {
      const double theta = 2.0 * std::numbers::pi * i / points;
      directions[i] = {std::cos(theta), std::sin(theta)};
    }
  }
  return directions[index];
}

/// The far end of the ray's chord through a shape's bounding disc (the shape lies inside it), and
/// the near end clamped at 0; nullopt when the ray misses the disc.
struct Chord {
  double near;
  double far;
};
std::optional<Chord> discChord(const ShapeInPlane& shape, const Eigen::Vector2d& c, const Eigen::Vector2d& u) {
  const Eigen::Vector2d to_disc = shape.diskCentre() - c;
  const double along = to_disc.dot(u);
  const double off_axis2 = to_disc.squaredNorm() - along * along;
  const double rho2 = shape.diskRadius() * shape.diskRadius();
  if (off_axis2 >= rho2) return std::nullopt;
  const double half_chord = std::sqrt(rho2 - off_axis2);
  if (along + half_chord <= 0.0) return std::nullopt;
  return Chord{std::max(0.0, along - half_chord), along + half_chord};
}

/// A point of [low, high] where the convex f is negative, if any: golden section on f, stopping
/// as soon as a negative value turns up.
template <class Function>
std::optional<double> negativePointOnSegment(const Function& f, double low, double high) {
  constexpr double kInverseGolden = 0.6180339887498949;
  double a = low, b = high;
  double x1 = b - kInverseGolden * (b - a), x2 = a + kInverseGolden * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 45; ++i) {
    if (f1 < 0.0) return x1;
    if (f2 < 0.0) return x2;
    if (f1 <= f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - kInverseGolden * (b - a);
      f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + kInverseGolden * (b - a);
      f2 = f(x2);
    }
  }
  return std::nullopt;
}

struct RayInterval {
  double enter;
  double exit;
  const ShapeInPlane* owner;  ///< the shape whose surface is crossed at `exit`
};

/// The interval one convex shape occupies on the ray c + t u, t >= 0, if any.
std::optional<RayInterval> rayInterval(const ShapeInPlane& shape, bool centre_inside, const Eigen::Vector2d& c,
                                       const Eigen::Vector2d& u) {
  const auto chord = discChord(shape, c, u);
  if (!chord) return std::nullopt;
  if (centre_inside) return RayInterval{0.0, rayRoot(shape, c, u, 0.0, chord->far), &shape};
  const auto inside = negativePointOnSegment([&](double t) { return shape.value(c + t * u); }, chord->near, chord->far);
  if (!inside) return std::nullopt;
  return RayInterval{rayRoot(shape, c, u, *inside, chord->near), rayRoot(shape, c, u, *inside, chord->far), &shape};
}

/// Where the ray leaves the union for good, if the union covers exactly one interval [0, r].
std::optional<RayInterval> unionExit(const PlaneUnion& section, const std::vector<bool>& centre_inside,
                                     const Eigen::Vector2d& c, const Eigen::Vector2d& u, double tolerance,
                                     std::vector<RayInterval>& intervals) {
  intervals.clear();
  for (std::size_t k = 0; k < section.shapes.size(); ++k) {
    if (auto interval = rayInterval(*section.shapes[k], centre_inside[k], c, u)) intervals.push_back(*interval);
  }
  std::sort(intervals.begin(), intervals.end(), [](const auto& a, const auto& b) { return a.enter < b.enter; });
  if (intervals.empty() || intervals.front().enter > 0.0) return std::nullopt;  // centre outside
  RayInterval chain = intervals.front();
  for (const auto& next : intervals) {
    if (next.enter > chain.exit + tolerance) return std::nullopt;  // a second crossing
    if (next.exit > chain.exit) chain = {0.0, next.exit, next.owner};
  }
  return chain;
}

/// One convex shape: every ray from an interior centre crosses once; neighbouring rays warm-start.
std::optional<SectionSamples> castPolarSingleConvex(const ShapeInPlane& shape, const Eigen::Vector2d& centre,
                                                    int points) {
  if (!(shape.value(centre) < 0.0)) return std::nullopt;
  SectionSamples samples;
  samples.points.reserve(points);
  samples.owners.assign(points, &shape);
  double previous_root = -1.0;
  for (int i = 0; i < points; ++i) {
    const Eigen::Vector2d& u = rayDirection(i, points);
    const auto chord = discChord(shape, centre, u);
    if (!chord) return std::nullopt;  // unreachable: the centre is inside the disc
    previous_root = rayRoot(shape, centre, u, 0.0, chord->far, previous_root);
    samples.points.push_back(centre + previous_root * u);
  }
  return samples;
}

}  // namespace

std::optional<SectionSamples> castPolarConvex(const PlaneUnion& section, const Eigen::Vector2d& centre, int points) {
  if (section.shapes.size() == 1) return castPolarSingleConvex(*section.shapes.front(), centre, points);
  const double tolerance = 1e-12 * section.diskBox().longestSide();
  std::vector<bool> centre_inside;
  for (const auto* shape : section.shapes) centre_inside.push_back(shape->value(centre) < 0.0);
  SectionSamples samples;
  samples.points.reserve(points);
  samples.owners.reserve(points);
  std::vector<RayInterval> intervals;
  for (int i = 0; i < points; ++i) {
    const Eigen::Vector2d& u = rayDirection(i, points);
    const auto exit = unionExit(section, centre_inside, centre, u, tolerance, intervals);
    if (!exit) return std::nullopt;
    samples.points.push_back(centre + exit->exit * u);
    samples.owners.push_back(exit->owner);
  }
  return samples;
}

std::optional<SectionSamples> castPolarSampled(const PlaneUnion& section, const Eigen::Vector2d& centre, int points) {
  constexpr int kSamplesPerRay = 96;
  if (!(section.value(centre) < 0.0)) return std::nullopt;
  const Box2 box = section.diskBox();
  const double ray_length = (box.high - box.low).norm() + (centre - 0.5 * (box.low + box.high)).norm();
  SectionSamples samples;
  for (int i = 0; i < points; ++i) {
    const Eigen::Vector2d& u = rayDirection(i, points);
    int crossings = 0;
    double t_inside = 0.0, t_outside = 0.0;
    bool was_inside = true;
    for (int k = 1; k <= kSamplesPerRay; ++k) {
      const double t = ray_length * k / kSamplesPerRay;
      const bool inside = section.value(centre + t * u) < 0.0;
      if (inside != was_inside) {
        ++crossings;
        if (crossings == 1) t_inside = ray_length * (k - 1) / kSamplesPerRay, t_outside = t;
      }
      was_inside = inside;
    }
    if (crossings != 1) return std::nullopt;
    const double t = rayRoot(section, centre, u, t_inside, t_outside);
    samples.points.push_back(centre + t * u);
    samples.owners.push_back(section.shapes[section.owner(samples.points.back())]);
  }
  return samples;
}

std::optional<SectionSamples> polarSection(const PlaneUnion& section, const Eigen::Vector2d& seed, int points,
                                           bool convex_shapes, int recentrings) {
  auto cast = [&](const Eigen::Vector2d& centre) {
    return convex_shapes ? castPolarConvex(section, centre, points) : castPolarSampled(section, centre, points);
  };
  // The first pass only moves the seed near the centroid, so a coarse one does.
  constexpr int kCoarseRays = 64;
  Eigen::Vector2d centre = seed;
  if (points > kCoarseRays) {
    const auto coarse = convex_shapes ? castPolarConvex(section, centre, kCoarseRays)
                                      : castPolarSampled(section, centre, kCoarseRays);
    if (!coarse) return std::nullopt;
    centre = polygonAreaCentroid(coarse->points).centroid;
  }
  for (int pass = 0; pass < recentrings; ++pass) {
    const auto samples = cast(centre);
    if (!samples) return std::nullopt;
    centre = polygonAreaCentroid(samples->points).centroid;  // METHOD 7.2 step 2
  }
  return cast(centre);
}

}  // namespace sonoservo::phantom::detail
