#pragma once
// Corners of a section's contour: the points where the boundary passes from one smooth surface to
// another (two shapes of a union, or a capped cylinder's side and cap). The normal jumps there, so
// uniform samples would cut the corner: the polygon moments would then vary non-smoothly with the
// pose, and the trapezoid rule of METHOD 4.1 would mix the two sides' normals on one edge.
// Each corner is located exactly and put into the contour twice, at the same point: first with the
// normal of the surface before it (counter-clockwise), then with the one after it. The zero-length
// edge between the copies adds nothing to the polygon moments (METHOD 2.3), and each copy's
// trapezoid weight ½ (x_{k+1} - x_{k-1}) is exactly the half-edge on its own side.
#include <cstddef>
#include <functional>
#include <optional>

#include "plane_restriction.hpp"
#include "section_samples.hpp"

namespace sonoservo::phantom::detail {

/// The boundary point at fraction s in (0, 1) of the way from sample k to sample k + 1 (cyclic),
/// in the sampling path's own parametrisation (the polar angle, or a line across the chord), so
/// that s -> point is continuous; nullopt where the path cannot find it.
/// `parameter` is its inverse: the fraction s at which a boundary point between samples k and k + 1 lies.
struct BoundaryBetweenSamples {
  std::function<std::optional<Eigen::Vector2d>(std::size_t k, double s)> point;
  std::function<double(std::size_t k, const Eigen::Vector2d& p)> parameter;
};

/// The owner of the boundary at p: the shape with the lowest F, and its active piece.
BoundaryOwner boundaryOwner(const PlaneUnion& section, const Eigen::Vector2d& p);

/// The corner near p where the two owners' surfaces meet in the plane: Newton on the system
/// (F_a, F_b) = 0 of the two smooth pieces restricted to the plane. nullopt when the surfaces are
/// nearly tangent there or a step exceeds `max_step`.
std::optional<Eigen::Vector2d> solveCorner(const BoundaryOwner& a, const BoundaryOwner& b, Eigen::Vector2d p,
                                           double max_step);

/// Attaches its owner to every sample, then, between each pair of consecutive samples whose owners
/// differ, locates the corner(s) (bisection on the owner along `between`, then solveCorner, to
/// rounding) and puts each one in as two vertices (owner before, owner after).
/// The vertex count stays the same: a corner at fraction t between samples k and k + 1 replaces
/// them (vertices k, k + 1 = the corner), and the neighbours k - 1 and k + 2 move to the mirror
/// images of the corner about samples k and k + 1 (fractions 1 - t of their intervals). So the
/// contour is a continuous function of the pose even when the corner crosses a sample ray (it then
/// holds three copies for an instant), and every other sample stays where it was.
/// Corners closer than 4 sample intervals to each other: each takes the nearest free sample before
/// and after it (no mirrored neighbours: the contour then jumps slightly when a corner crosses a
/// ray). Only when the corners outnumber half the samples are they inserted without replacement
/// (count grows by two per corner). Two owner changes closer together than one sample spacing
/// that return to the same owner (A -> B -> A between two samples) are not seen.
void attachOwnersAndCorners(const PlaneUnion& section, SectionSamples& samples, const BoundaryBetweenSamples& between);

}  // namespace sonoservo::phantom::detail
