#pragma once
// Polar ray casting of a star-shaped section (METHOD 7.2, 9.2): rays at given polar angles about a
// centre, P_0 on the +X ray (angle 0), counter-clockwise; each ray's boundary crossing is
// bracketed, then solved by safeguarded Newton to machine precision, so the vertices move smoothly
// with the pose. The slicer's rays are spaced at uniform arc length (arcLengthSection).
#include <optional>
#include <vector>

#include "plane_restriction.hpp"
#include "section_samples.hpp"

namespace sonoservo::phantom::detail {

/// Polar angles of the rays, one per vertex: angles[0] = 0 (the +X ray), strictly increasing, < 2π.
using RayAngles = std::vector<double>;

/// Dense rays per output vertex for the arc-length table of arcLengthSection.
inline constexpr int kArcLengthOversampling = 4;

/// θ_i = 2π i / L.
RayAngles uniformAngles(int points);

/// The angles (about `centre`, in [0, 2π)) at which `points` rays meet the closed polyline `dense`
/// (counter-clockwise about the centre, on the contour, corners as repeated vertices) at uniform
/// arc length from the +X ray: the cumulative chord length is inverted by C¹ cubic Hermite
/// interpolation in angle. angles[0] = 0.
RayAngles arcLengthAngles(const std::vector<Eigen::Vector2d>& dense, const Eigen::Vector2d& centre, int points);

/// Rays over a union of convex shapes: the exact interval each shape occupies on the ray is found
/// (convex along the ray), and the intervals must chain into one [0, r]. Returns nullopt when a
/// ray crosses the boundary more than once or the centre is outside the union (not star-shaped).
/// `with_corners`: attach owners and insert the exact corners (corners.hpp); otherwise only the
/// points are filled (intermediate passes).
std::optional<SectionSamples> castPolarConvex(const PlaneUnion& section, const Eigen::Vector2d& centre,
                                              const RayAngles& angles, bool with_corners = true);

/// Rays over any union: F is sampled along each ray to count crossings (coarse, so thin features
/// between samples can be missed), then the single crossing is solved exactly.
std::optional<SectionSamples> castPolarSampled(const PlaneUnion& section, const Eigen::Vector2d& centre,
                                               const RayAngles& angles, bool with_corners = true);

/// `points` vertices at uniform arc length about `centre`, P_0 on its +X ray: a dense uniform-angle
/// pass (kArcLengthOversampling × points rays, with its exact corners) gives the cumulative arc
/// length as a function of the angle; each target arc length s_i = S i / L is turned into an angle and cast exactly,
/// with the corners. Every step is continuous in the pose (fixed ray counts, interpolation), so the vertices stay
/// smooth functions of it. nullopt if a cast fails (not star-shaped).
std::optional<SectionSamples> arcLengthSection(const PlaneUnion& section, const Eigen::Vector2d& centre, int points,
                                               bool convex_shapes);

/// A coarse cast about `seed` gives a first centroid; then `recentrings` uniform-angle casts, each
/// recentring on the polygon's centroid (METHOD 7.2 step 2); then arcLengthSection about that
/// centre. Fixed counts, so the result stays a smooth function of the pose. nullopt if a cast fails.
std::optional<SectionSamples> polarSection(const PlaneUnion& section, const Eigen::Vector2d& seed, int points,
                                           bool convex_shapes, int recentrings = 2);

}  // namespace sonoservo::phantom::detail
