#pragma once
// Exact image moments of a polygonal section (METHOD 2.3) and central moments (METHOD 5.2).
#include <Eigen/Core>
#include <vector>

namespace sonoservo {
inline namespace core {

/// Raw moments m_ij = ∬_S x^i y^j dx dy for i + j <= 3 (METHOD 2.1), in m^(2+i+j).
struct RawMoments {
  static constexpr int kMaxOrder = 3;
  double m[kMaxOrder + 1][kMaxOrder + 1] = {};  ///< m[i][j]; entries with i + j > 3 stay 0

  /// m_ij, with 0 for negative indices (METHOD 4: their coefficient vanishes anyway).
  double operator()(int i, int j) const { return (i < 0 || j < 0) ? 0.0 : m[i][j]; }
  double area() const { return m[0][0]; }
};

/// Central moments mu_pq for p + q <= 3 and the centroid (METHOD 5.2).
struct CentralMoments {
  double xg = 0, yg = 0;
  double mu[RawMoments::kMaxOrder + 1][RawMoments::kMaxOrder + 1] = {};
  double operator()(int p, int q) const { return (p < 0 || q < 0) ? 0.0 : mu[p][q]; }
};

/// Explicit order <= 3 polygon formulas of METHOD 2.3, vertices taken cyclically. The result is
/// signed: a clockwise vertex order gives negated moments (callers orient contours first).
RawMoments polygonMoments(const std::vector<Eigen::Vector2d>& vertices);

/// The general-order polygon formula of METHOD 2.3 (any p, q >= 0), signed like polygonMoments.
double polygonMoment(const std::vector<Eigen::Vector2d>& vertices, int p, int q);

/// Raw moments about the origin from the moments about a point c (binomial shift: no cancellation
/// when the moments about c are central moments).
RawMoments shiftedMoments(const RawMoments& about_c, const Eigen::Vector2d& c);

/// Area and centroid only (orders 0 and 1), one cheap pass.
Eigen::Vector3d areaAndFirstMoments(const std::vector<Eigen::Vector2d>& vertices);

/// Central moments from raw moments (METHOD 5.2 binomial expansion). Requires m00 != 0.
CentralMoments centralMoments(const RawMoments& raw);

/// Binomial coefficient C(n, k) for small n.
double binomial(int n, int k);

}  // namespace core
}  // namespace sonoservo
