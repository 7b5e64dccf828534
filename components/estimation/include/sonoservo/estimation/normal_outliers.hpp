#pragma once
// Spatial consistency of the estimated normals along the contour (METHOD 12.1, "fall back ... to
// the neighbours' median"). On unions the same-index points slide across the section's corners,
// where the surface has a kink: for a few frames the parabola or line of those indices fits two
// surfaces at once and their normals come out 20-90 degrees wrong, while the neighbours on either
// side are right. A few such normals with a large |K| weigh as much in L as the rest of the
// contour. A normal is kept when it agrees with the median normal of its left neighbours or with
// that of its right neighbours (so a true corner, where the two sides differ, is kept); otherwise
// it is replaced by the closer of the two side medians.
#include <Eigen/Core>

namespace sonoservo::estimation {

struct NormalOutlierOptions {
  double max_angle = 0.35;  ///< rad (20 deg) from both side medians before a normal is replaced; 0 disables
  int window = 5;           ///< neighbours per side in each median
  void validate() const;    ///< throws std::invalid_argument naming the option
};

/// Replaces inconsistent columns of the 3 x L unit normals (cyclic contour order) in place and
/// returns how many it replaced. Zero columns (undefined normals) are neither used nor replaced.
int replaceNormalOutliers(Eigen::Matrix3Xd& normals, const NormalOutlierOptions& options);

}  // namespace sonoservo::estimation
