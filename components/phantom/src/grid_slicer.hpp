#pragma once
// The robust path for sections that are not star-shaped about their centre: the topology comes from
// the sign of F on a grid (OpenCV findContours), then the outline is projected onto the surface
// and resampled uniformly by arc length. Accurate but not smooth in the pose (the grid outline
// jumps), so the polar path is preferred whenever it applies.
#include <vector>

#include "plane_restriction.hpp"
#include "section_samples.hpp"

namespace sonoservo::phantom::detail {

/// Outer outlines (probe x, y, on the grid) of every connected part of {F < 0} inside the box,
/// traced on a grid with `resolution` cells along the box's longer side.
/// Throws UnsupportedSection if a part has a hole (one contour cannot describe it).
std::vector<std::vector<Eigen::Vector2d>> traceOutlines(const PlaneUnion& field, const Box2& box, int resolution);

/// Projects an outline onto the boundary F = 0 and resamples it to `points` vertices equally spaced
/// by arc length, counter-clockwise, starting on the +X ray from its centroid (METHOD 9.2).
SectionSamples resampleOutline(const PlaneUnion& field, std::vector<Eigen::Vector2d> outline, int points,
                               double grid_step);

}  // namespace sonoservo::phantom::detail
