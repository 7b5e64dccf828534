#pragma once
// Resampling a closed polygon at uniform polar angles about its centroid (METHOD 9.2):
// P1 on the +X ray from the centroid, then counter-clockwise, θ_i = 2π (i-1) / L.
#include <Eigen/Core>
#include <vector>

namespace sonoservo::imaging {

/// Area centroid of a closed polygon (either orientation). Throws std::invalid_argument if degenerate.
Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& polygon);

/// For each ray from `centre` the farthest crossing with the polygon. Throws std::invalid_argument
/// if a ray misses the polygon (centre outside it) or count < 3.
std::vector<Eigen::Vector2d> resamplePolar(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& centre,
                                           int count);

}  // namespace sonoservo::imaging
