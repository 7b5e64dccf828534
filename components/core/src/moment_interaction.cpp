#include "sonoservo/core/moment_interaction.hpp"

namespace sonoservo {

Eigen::Vector2d normalToK(const Eigen::Vector3d& f) {
  const double in_plane = f.x() * f.x() + f.y() * f.y();  // (3.28)
  return {f.x() * f.z() / in_plane, f.y() * f.z() / in_plane};
}

ContourIntegrals contourIntegrals(const Contour& c) {
  ContourIntegrals out;
  const std::size_t n = c.points.size();
  constexpr int kOrder = ContourIntegrals::kMaxOrder;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& prev = c.points[k == 0 ? n - 1 : k - 1];
    const Eigen::Vector2d& next = c.points[k + 1 == n ? 0 : k + 1];
    const Eigen::Vector2d K = normalToK(c.normals[k]);
    // Trapezoid weights of vertex k in ∮ g dx and ∮ g dy (METHOD 4.1).
    const double wx = 0.5 * (next.x() - prev.x()) * K.y();
    const double wy = 0.5 * (next.y() - prev.y()) * K.x();
    const double x = c.points[k].x(), y = c.points[k].y();
    double xp = 1.0;
    for (int p = 0; p <= kOrder; ++p) {
      double xpyq = xp;
      for (int q = 0; p + q <= kOrder; ++q) {
        out.xm[p][q] += xpyq * wx;
        out.ym[p][q] += xpyq * wy;
        xpyq *= y;
      }
      xp *= x;
    }
  }
  return out;
}

MomentInteraction momentInteraction(const RawMoments& m, const ContourIntegrals& ci) {
  MomentInteraction out;
  for (int i = 0; i <= RawMoments::kMaxOrder; ++i)
    for (int j = 0; i + j <= RawMoments::kMaxOrder; ++j) {
      RowVector6d& L = out.L[i][j];
      L[0] = -i * m(i - 1, j);                                  // m_vx  (3.34)
      L[1] = -j * m(i, j - 1);                                  // m_vy
      L[2] = ci.xm[i][j] - ci.ym[i][j];                         // m_vz
      L[3] = ci.xm[i][j + 1] - ci.ym[i][j + 1];                 // m_wx
      L[4] = -ci.xm[i + 1][j] + ci.ym[i + 1][j];                // m_wy
      L[5] = i * m(i - 1, j + 1) - j * m(i + 1, j - 1);         // m_wz
    }
  return out;
}

MomentInteraction momentInteraction(const Contour& ccw_contour) {
  return momentInteraction(polygonMoments(ccw_contour.points), contourIntegrals(ccw_contour));
}

}  // namespace sonoservo
