#include "polar_slicer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "corners.hpp"
#include "polygon_measures.hpp"

namespace sonoservo::phantom::detail {
namespace {

/// The angle at fractional index k + s, between rays k and k + 1 (the last ray's successor is
/// 2π): linear in s, so a point between two rays moves continuously with s (corner location).
double angleBetween(const RayAngles& angles, std::size_t k, double s) {
  const double next = k + 1 < angles.size() ? angles[k + 1] : 2.0 * std::numbers::pi;
  return angles[k] + s * (next - angles[k]);
}

Eigen::Vector2d direction(double theta) { return {std::cos(theta), std::sin(theta)}; }

/// The inverse: the fraction s at which the point p, seen from the centre, lies between rays
/// `k` and `k + 1`.
double fractionBetweenRays(const RayAngles& angles, std::size_t k, const Eigen::Vector2d& centre,
                           const Eigen::Vector2d& p) {
  const double next = k + 1 < angles.size() ? angles[k + 1] : 2.0 * std::numbers::pi;
  const Eigen::Vector2d d = p - centre;
  const double past_ray = std::remainder(std::atan2(d.y(), d.x()) - angles[k], 2.0 * std::numbers::pi);
  return past_ray / (next - angles[k]);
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

auto polarFraction(const Eigen::Vector2d& centre, const RayAngles& angles) {
  return
      [centre, &angles](std::size_t k, const Eigen::Vector2d& p) { return fractionBetweenRays(angles, k, centre, p); };
}

/// Where the ray from a centre inside the convex shape leaves it (warm-started from `guess`).
std::optional<double> singleConvexExit(const ShapeInPlane& shape, const Eigen::Vector2d& centre,
                                       const Eigen::Vector2d& u, double guess = -1.0) {
  const auto chord = discChord(shape, centre, u);
  if (!chord) return std::nullopt;  // unreachable: the centre is inside the disc
  return rayRoot(shape, centre, u, 0.0, chord->far, guess);
}

/// One convex shape: every ray from an interior centre crosses once; neighbouring rays warm-start.
/// A capped cylinder's section has corners (side to cap), located between the rays.
std::optional<SectionSamples> castPolarSingleConvex(const PlaneUnion& section, const Eigen::Vector2d& centre,
                                                    const RayAngles& angles, bool with_corners) {
  const ShapeInPlane& shape = *section.shapes.front();
  if (!(shape.value(centre) < 0.0)) return std::nullopt;
  SectionSamples samples;
  samples.points.reserve(angles.size());
  double previous_root = -1.0;
  for (const double theta : angles) {
    const Eigen::Vector2d u = direction(theta);
    const auto root = singleConvexExit(shape, centre, u, previous_root);
    if (!root) return std::nullopt;
    previous_root = *root;
    samples.points.push_back(centre + previous_root * u);
  }
  auto between = [&](std::size_t k, double s) -> std::optional<Eigen::Vector2d> {
    const Eigen::Vector2d u = direction(angleBetween(angles, k, s));
    const auto root = singleConvexExit(shape, centre, u);
    if (!root) return std::nullopt;
    return centre + *root * u;
  };
  if (with_corners) attachOwnersAndCorners(section, samples, {between, polarFraction(centre, angles)});
  return samples;
}

/// Where the ray c + t u leaves the union for good, F sampled along it to count crossings
/// (kSamplesPerRay, so thin features between samples can be missed); nullopt unless exactly one.
std::optional<double> sampledRayExit(const PlaneUnion& section, const Eigen::Vector2d& centre, const Eigen::Vector2d& u,
                                     double ray_length) {
  constexpr int kSamplesPerRay = 96;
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
  return rayRoot(section, centre, u, t_inside, t_outside);
}

/// One vertex per ray angle from `exit_along` (nullopt if a ray fails), then owners and corners.
template <class ExitAlong>
std::optional<SectionSamples> castRays(const PlaneUnion& section, const Eigen::Vector2d& centre,
                                       const RayAngles& angles, bool with_corners, const ExitAlong& exit_along) {
  SectionSamples samples;
  samples.points.reserve(angles.size());
  for (const double theta : angles) {
    const auto p = exit_along(direction(theta));
    if (!p) return std::nullopt;
    samples.points.push_back(*p);
  }
  if (with_corners) {
    attachOwnersAndCorners(section, samples,
                           {[&](std::size_t k, double s) { return exit_along(direction(angleBetween(angles, k, s))); },
                            polarFraction(centre, angles)});
  }
  return samples;
}

}  // namespace

std::optional<SectionSamples> castPolarConvex(const PlaneUnion& section, const Eigen::Vector2d& centre,
                                              const RayAngles& angles, bool with_corners) {
  if (section.shapes.size() == 1) return castPolarSingleConvex(section, centre, angles, with_corners);
  const double tolerance = 1e-12 * section.diskBox().longestSide();
  std::vector<bool> centre_inside;
  for (const auto* shape : section.shapes) centre_inside.push_back(shape->value(centre) < 0.0);
  std::vector<RayInterval> intervals;
  auto exit_along = [&](const Eigen::Vector2d& u) -> std::optional<Eigen::Vector2d> {
    const auto exit = unionExit(section, centre_inside, centre, u, tolerance, intervals);
    if (!exit) return std::nullopt;
    return centre + exit->exit * u;
  };
  return castRays(section, centre, angles, with_corners, exit_along);
}

std::optional<SectionSamples> castPolarSampled(const PlaneUnion& section, const Eigen::Vector2d& centre,
                                               const RayAngles& angles, bool with_corners) {
  if (!(section.value(centre) < 0.0)) return std::nullopt;
  const Box2 box = section.diskBox();
  const double ray_length = (box.high - box.low).norm() + (centre - 0.5 * (box.low + box.high)).norm();
  auto exit_along = [&](const Eigen::Vector2d& u) -> std::optional<Eigen::Vector2d> {
    const auto t = sampledRayExit(section, centre, u, ray_length);
    if (!t) return std::nullopt;
    return centre + *t * u;
  };
  return castRays(section, centre, angles, with_corners, exit_along);
}

RayAngles uniformAngles(int points) {
  RayAngles angles(points);
  for (int i = 0; i < points; ++i) angles[i] = 2.0 * std::numbers::pi * i / points;
  return angles;
}

RayAngles arcLengthAngles(const std::vector<Eigen::Vector2d>& dense, const Eigen::Vector2d& centre, int points) {
  const double full_turn = 2.0 * std::numbers::pi;
  // Knots: the dense vertices' polar angles (unwrapped, increasing) and cumulative chord lengths.
  // A corner's second copy adds a zero-length chord and is dropped.
  std::vector<double> knot_angle, knot_length;
  auto angle_of = [&](const Eigen::Vector2d& p) { return std::atan2(p.y() - centre.y(), p.x() - centre.x()); };
  knot_angle.push_back(angle_of(dense[0]));
  knot_length.push_back(0.0);
  for (std::size_t j = 1; j <= dense.size(); ++j) {
    const Eigen::Vector2d& p = dense[j % dense.size()];
    const double chord = (p - dense[j - 1]).norm();
    if (!(chord > 0.0)) continue;
    const double step = std::remainder(angle_of(p) - knot_angle.back(), full_turn);
    knot_angle.push_back(knot_angle.back() + (step > 0.0 ? step : step + full_turn));
    knot_length.push_back(knot_length.back() + chord);
  }
  const auto n = static_cast<std::ptrdiff_t>(knot_angle.size()) - 1;  // knot n = knot 0 one turn on
  const double perimeter = knot_length[n];
  auto wrap = [&](std::ptrdiff_t j, double& turns) {
    const std::ptrdiff_t w = ((j % n) + n) % n;
    turns = static_cast<double>((j - w) / n);
    return w;
  };
  auto length_at = [&](std::ptrdiff_t j) {
    double turns;
    const auto w = wrap(j, turns);
    return knot_length[w] + turns * perimeter;
  };
  auto angle_at = [&](std::ptrdiff_t j) {
    double turns;
    const auto w = wrap(j, turns);
    return knot_angle[w] + turns * full_turn;
  };
  // dθ/ds at knot j: the centred secant (Catmull-Rom), so the interpolant is C¹ in s and the
  // vertex angles are C¹ in the pose (a piecewise-linear inverse would put kinks into the
  // finite differences of the moments whenever a target crosses a knot).
  auto slope = [&](std::ptrdiff_t j) {
    return (angle_at(j + 1) - angle_at(j - 1)) / (length_at(j + 1) - length_at(j - 1));
  };
  // The +X ray (angle 0, i.e. 2π k) may fall between knots (a corner's window moves the first
  // dense vertex): its arc length, by linear interpolation in angle.
  std::ptrdiff_t j = 0;
  const double origin_angle = full_turn * std::ceil(knot_angle[0] / full_turn - 1e-15);
  while (angle_at(j + 1) <= origin_angle) ++j;
  const double origin =
      length_at(j) + (origin_angle - angle_at(j)) / (angle_at(j + 1) - angle_at(j)) * (length_at(j + 1) - length_at(j));
  RayAngles angles(points, 0.0);
  for (int i = 1; i < points; ++i) {
    const double target = origin + perimeter * i / points;
    while (length_at(j + 1) <= target) ++j;
    const double s0 = length_at(j), s1 = length_at(j + 1), a0 = angle_at(j), a1 = angle_at(j + 1);
    const double span = s1 - s0;
    const double t = (target - s0) / span;
    // Cubic Hermite on [s_j, s_j+1], clamped to the segment's angles (monotone whatever the slopes).
    const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
    const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
    const double theta = h00 * a0 + h10 * span * slope(j) + h01 * a1 + h11 * span * slope(j + 1);
    angles[i] = std::clamp(theta, a0, a1) - origin_angle;
  }
  return angles;
}

std::optional<SectionSamples> arcLengthSection(const PlaneUnion& section, const Eigen::Vector2d& centre, int points,
                                               bool convex_shapes) {
  auto cast = [&](const RayAngles& angles, bool with_corners) {
    return convex_shapes ? castPolarConvex(section, centre, angles, with_corners)
                         : castPolarSampled(section, centre, angles, with_corners);
  };
  const RayAngles dense_angles = uniformAngles(kArcLengthOversampling * points);
  // With its exact corners: a chord cutting a corner would make the perimeter kink in the pose
  // whenever the corner crosses a dense ray.
  const auto dense = cast(dense_angles, true);
  if (!dense) return std::nullopt;
  return cast(arcLengthAngles(dense->points, centre, points), true);
}

std::optional<SectionSamples> polarSection(const PlaneUnion& section, const Eigen::Vector2d& seed, int points,
                                           bool convex_shapes, int recentrings) {
  auto uniform_cast = [&](const Eigen::Vector2d& centre, int rays) {
    const RayAngles angles = uniformAngles(rays);
    return convex_shapes ? castPolarConvex(section, centre, angles, false)
                         : castPolarSampled(section, centre, angles, false);
  };
  // The first pass only moves the seed near the centroid, so a coarse one does.
  constexpr int kCoarseRays = 64;
  Eigen::Vector2d centre = seed;
  if (points > kCoarseRays) {
    const auto coarse = uniform_cast(centre, kCoarseRays);
    if (!coarse) return std::nullopt;
    centre = polygonAreaCentroid(coarse->points).centroid;
  }
  for (int pass = 0; pass < recentrings; ++pass) {
    const auto samples = uniform_cast(centre, points);
    if (!samples) return std::nullopt;
    centre = polygonAreaCentroid(samples->points).centroid;  // METHOD 7.2 step 2
  }
  return arcLengthSection(section, centre, points, convex_shapes);
}

}  // namespace sonoservo::phantom::detail
