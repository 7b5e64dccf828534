#pragma once
// In-image tangents s_di of a polar-resampled contour (METHOD 9.10, 12.2).
#include <Eigen/Core>
#include <vector>

namespace sonoservo::estimation {

/// Unit tangents (P_{i+1} - P_{i-1}) / |.|, taken cyclically (METHOD 9.10 "simple").
std::vector<Eigen::Vector2d> centralDifferenceTangents(const std::vector<Eigen::Vector2d>& points);

/// Low-pass of the polar radius r(theta_i) = |P_i - centre| at uniform angles theta_i = 2 pi i / L,
/// keeping harmonics 0..harmonics (METHOD 12.2). Returns the smoothed points and their unit
/// tangents dP/dtheta = r' u + r u_perp (counter-clockwise sense).
struct FourierContour {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> tangents;
};
FourierContour fourierSmoothedContour(const std::vector<Eigen::Vector2d>& polar_points, const Eigen::Vector2d& centre,
                                      int harmonics);

}  // namespace sonoservo::estimation
