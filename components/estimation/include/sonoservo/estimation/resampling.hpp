#pragma once
// Contour resampling with index correspondence (METHOD 9.2): L points at uniform polar angles
// theta_i = 2 pi i / L about the section centroid, P_0 on the +X ray, counter-clockwise, so that
// index i in successive frames is the "same" virtual point.
#include <Eigen/Core>
#include <vector>

#include "sonoservo/core/contour.hpp"

namespace sonoservo::estimation {

/// Where the in-image tangent s_di comes from (METHOD 9.10, 12.2).
enum class TangentSource {
  CentralDifference,  ///< (P_{i+1} - P_{i-1}) normalised: the thesis's choice, noise sensitive
  FourierSmoothed,    ///< derivative of a Fourier low-pass of r(theta) (METHOD 12.2)
};

struct ResamplingOptions {
  int point_count = 400;  ///< L (METHOD 9.2)
  TangentSource tangent_source = TangentSource::CentralDifference;
  int fourier_harmonics = 16;  ///< harmonics of r(theta) kept by the low-pass (FourierSmoothed)
  /// Also replace the resampled points by the low-passed r(theta) (a snake-like regularisation).
  bool smooth_points = false;
  /// A ray crossing the contour at distances that differ by more than this (m) makes the section
  /// "not star-shaped"; smaller spreads are contour noise (0.4 mm noise crosses rays several times).
  double star_shape_tolerance = 3e-3;

  /// Throws std::invalid_argument naming the bad option.
  void validate() const;
};

struct ResampledContour {
  std::vector<Eigen::Vector2d> points;                 ///< L probe-frame points, P_0 on +X, counter-clockwise
  std::vector<Eigen::Vector2d> tangents;               ///< unit in-image tangents s_di (counter-clockwise sense)
  std::vector<Eigen::Vector3d> normals;                ///< input normals interpolated at the points (unit), or empty
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< area centroid (xg, yg) of the input polygon
  bool star_shaped = true;  ///< false when some ray crossed the contour more than once (beyond the tolerance)

  std::size_t size() const { return points.size(); }
};

/// Resamples a contour given with any number of points, any start and either orientation.
/// When a ray crosses the contour more than once the outermost crossing is taken and
/// star_shaped is false. Throws sonoservo::InvalidContour for fewer than 3 points, non-finite
/// coordinates or normals, a normal count that differs from the point count, a zero area, or a
/// centroid outside the section (a ray that misses the contour).
ResampledContour resampleContour(const Contour& contour, const ResamplingOptions& options = {});

}  // namespace sonoservo::estimation
