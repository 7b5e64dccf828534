#pragma once
// Polar ray casting of a star-shaped section (METHOD 7.2, 9.2): L rays at θ_i = 2π i / L about a
// centre, P_0 on the +X ray, counter-clockwise; each ray's boundary crossing is bracketed, then
// solved by safeguarded Newton to machine precision, so the vertices move smoothly with the pose.
#include <optional>

#include "plane_restriction.hpp"
#include "section_samples.hpp"

namespace sonoservo::phantom::detail {

/// Rays over a union of convex shapes: the exact interval each shape occupies on the ray is found
/// (convex along the ray), and the intervals must chain into one [0, r]. Returns nullopt when a
/// ray crosses the boundary more than once or the centre is outside the union (not star-shaped).
std::optional<SectionSamples> castPolarConvex(const PlaneUnion& section, const Eigen::Vector2d& centre, int points);

/// Rays over any union: F is sampled along each ray to count crossings (coarse, so thin features
/// between samples can be missed), then the single crossing is solved exactly.
std::optional<SectionSamples> castPolarSampled(const PlaneUnion& section, const Eigen::Vector2d& centre, int points);

/// A coarse cast about `seed` gives a first centroid; then `recentrings` times: cast and recentre on
/// the polygon's centroid; then the final cast. Fixed counts, so the result stays a smooth function
/// of the pose (METHOD 7.2 step 2). nullopt if any cast fails.
std::optional<SectionSamples> polarSection(const PlaneUnion& section, const Eigen::Vector2d& seed, int points,
                                           bool convex_shapes, int recentrings = 2);

}  // namespace sonoservo::phantom::detail
