#pragma once
// How many of the probe's 6 degrees of freedom a feature set fixes at a pose: the numerical rank
// of its interaction matrix L there (METHOD 7, eq. 5.1-5.3). Fewer than 6 (five features, or a
// section symmetric enough that two rows coincide) means that servoing to s* leaves a motion
// free: the reached pose may differ from the pose s* was captured at without any error in s.
#include <Eigen/SVD>

namespace sonoservo {
inline namespace core {

/// Singular values of L, each row scaled to unit norm first (the features have different units:
/// m, rad, m^-1, ...), above `relative_tolerance` times the largest one. 0 for an empty or zero L;
/// at most min(rows, 6). The columns still mix m/s and rad/s, so the threshold only catches rank
/// deficiency to numerical precision (coincident rows, fewer than 6 features), not weak conditioning.
inline int constrainedDofs(const Eigen::MatrixXd& L, double relative_tolerance = 1e-9) {
  if (L.size() == 0 || !L.allFinite()) return 0;
  Eigen::MatrixXd scaled = L;
  for (Eigen::Index r = 0; r < scaled.rows(); ++r)
    if (const double n = scaled.row(r).norm(); n > 0) scaled.row(r) /= n;
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
  if (sigma.size() == 0 || sigma(0) <= 0) return 0;
  return static_cast<int>((sigma.array() > relative_tolerance * sigma(0)).count());
}

}  // namespace core
}  // namespace sonoservo
