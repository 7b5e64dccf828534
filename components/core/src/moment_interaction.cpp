#include "sonoservo/core/moment_interaction.hpp"

namespace sonoservo {
inline namespace core {

ContourIntegrals contourIntegrals(const Contour& c) { return contourIntegrals(c.points, c.normals); }

ContourIntegrals contourIntegrals(const std::vector<Eigen::Vector2d>& points,
                                  const std::vector<Eigen::Vector3d>& normals) {
  constexpr int N = ContourIntegrals::kMaxOrder;
  // acc[p][q] = (xm_pq, ym_pq): both integrals share the monomial, so they ride in one SIMD pair.
  Eigen::Array2d acc[N + 1][N + 1];
  for (auto& row : acc)
    for (auto& a : row) a.setZero();
  const std::size_t n = points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& prev = points[k == 0 ? n - 1 : k - 1];
    const Eigen::Vector2d& next = points[k + 1 == n ? 0 : k + 1];
    const Eigen::Vector2d K = normalToK(normals[k]);
    // Trapezoid weights of vertex k in ∮ g Ky dx and ∮ g Kx dy (METHOD 4.1).
    const Eigen::Array2d w(0.5 * (next.x() - prev.x()) * K.y(), 0.5 * (next.y() - prev.y()) * K.x());
    const double x = points[k].x(), y = points[k].y();
    const double xp[N + 1] = {1, x, x * x, x * x * x, x * x * x * x};
    const double yq[N + 1] = {1, y, y * y, y * y * y, y * y * y * y};
    for (int p = 0; p <= N; ++p)
      for (int q = 0; q <= N; ++q)
        if (p + q <= N) acc[p][q] += (xp[p] * yq[q]) * w;
  }
  ContourIntegrals out;
  for (int p = 0; p <= N; ++p)
    for (int q = 0; p + q <= N; ++q) {
      out.xm[p][q] = acc[p][q][0];
      out.ym[p][q] = acc[p][q][1];
    }
  return out;
}

MomentInteraction momentInteraction(const RawMoments& m, const ContourIntegrals& ci) {
  MomentInteraction out;
  for (int i = 0; i <= RawMoments::kMaxOrder; ++i)
    for (int j = 0; i + j <= RawMoments::kMaxOrder; ++j) {
      RowVector6d& L = out.L[i][j];
      L[0] = -i * m(i - 1, j);                           // m_vx  (3.34)
      L[1] = -j * m(i, j - 1);                           // m_vy
      L[2] = ci.xm[i][j] - ci.ym[i][j];                  // m_vz
      L[3] = ci.xm[i][j + 1] - ci.ym[i][j + 1];          // m_wx
      L[4] = -ci.xm[i + 1][j] + ci.ym[i + 1][j];         // m_wy
      L[5] = i * m(i - 1, j + 1) - j * m(i + 1, j - 1);  // m_wz
    }
  return out;
}

MomentInteraction momentInteraction(const Contour& ccw_contour) {
  return momentInteraction(polygonMoments(ccw_contour.points), contourIntegrals(ccw_contour));
}

}  // namespace core
}  // namespace sonoservo
