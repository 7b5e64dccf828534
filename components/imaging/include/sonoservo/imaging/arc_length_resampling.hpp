#pragma once
// Turning an extracted section polygon into the contour the loop uses, shared by the simulator's
// binary sensor and the graph's segmentation component so both see exactly the same points.
#include <Eigen/Core>
#include <vector>

#include "sonoservo/core/image_geometry.hpp"

namespace sonoservo::imaging {

/// `count` points at uniform arc length along the closed polygon, P_0 where the +X ray from the
/// centroid leaves the section (outermost crossing), counter-clockwise: the slicer's sampling
/// (METHOD 9.2). Uniform polar angles would not do: sections of asymmetric objects are not
/// star-shaped about their centroid, and the farthest crossing of a ray then jumps between lobes
/// from frame to frame.
std::vector<Eigen::Vector2d> resampleArcLength(const std::vector<Eigen::Vector2d>& polygon, int count);

/// Even-odd rule.
bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// True when a point lies within one pixel of the image border: a section cut by the border has
/// the border in its contour, so its moments are not the section's.
bool touchesImageBorder(const std::vector<Eigen::Vector2d>& points, const ImageGeometry& geometry);

}  // namespace sonoservo::imaging
