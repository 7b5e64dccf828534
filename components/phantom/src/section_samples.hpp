#pragma once
// One section's boundary as found by a slicing path: vertices (probe x, y) and the shape that owns
// the surface at each vertex (its gradient is the vertex normal); and the two root finders that put
// vertices on the surface, shared by the polar and grid paths.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "plane_restriction.hpp"

namespace sonoservo::phantom::detail {

/// Who owns the boundary at a vertex: a shape, and the smooth piece of its F that is active there
/// (Shape::pieceCount). The vertex normal is that piece's gradient.
struct BoundaryOwner {
  const ShapeInPlane* shape = nullptr;
  int piece = 0;
  bool operator==(const BoundaryOwner&) const = default;
};

/// The slicing paths fill `points` only; `owners` is attached with the corners (corners.hpp).
/// At a corner the contour holds two vertices at the same point, owned by the two sides.
struct SectionSamples {
  std::vector<Eigen::Vector2d> points;
  std::vector<BoundaryOwner> owners;
};

/// Moves p onto the zero set of the field by Newton steps along the in-plane gradient, each step at
/// most max_step long. Works with ShapeInPlane and PlaneUnion.
template <class Field>
Eigen::Vector2d projectOntoBoundary(const Field& field, Eigen::Vector2d p, double max_step, int iterations = 12) {
  for (int i = 0; i < iterations; ++i) {
    const double f = field.value(p);
    const Eigen::Vector2d g = field.planeGradient(p);
    const double g2 = g.squaredNorm();
    if (f == 0.0 || g2 == 0.0) break;
    Eigen::Vector2d step = (f / g2) * g;
    if (step.norm() > max_step) step *= max_step / step.norm();
    p -= step;
    if (step.norm() < 1e-15 * max_step) break;
  }
  return p;
}

/// Root of the field along c + t u between t_inside (F < 0) and t_outside (F >= 0): Newton steps
/// with dF/dt = (s∇F)_xy · u (METHOD 7.2), replaced by bisection whenever they leave the bracket.
/// `guess` (e.g. the neighbouring ray's root) only speeds it up: the root is polished to machine
/// precision whatever the start, so it is a smooth function of the pose.
template <class Field>
double rayRoot(const Field& field, const Eigen::Vector2d& c, const Eigen::Vector2d& u, double t_inside,
               double t_outside, double guess = -1.0) {
  const bool guess_in_bracket = guess > std::min(t_inside, t_outside) && guess < std::max(t_inside, t_outside);
  double t = guess_in_bracket ? guess : 0.5 * (t_inside + t_outside);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector2d gradient;
    const double f = field.valueAndPlaneGradient(c + t * u, gradient);
    if (f == 0.0) return t;
    (f < 0.0 ? t_inside : t_outside) = t;
    const double slope = gradient.dot(u);
    const double newton = t - f / slope;
    const bool inside_bracket =
        std::isfinite(newton) && newton > std::min(t_inside, t_outside) && newton < std::max(t_inside, t_outside);
    const double next = inside_bracket ? newton : 0.5 * (t_inside + t_outside);
    const double scale = std::max({std::abs(t_inside), std::abs(t_outside), 1e-300});
    if (std::abs(next - t) <= 4e-16 * scale) return next;
    t = next;
  }
  return t;
}

}  // namespace sonoservo::phantom::detail
