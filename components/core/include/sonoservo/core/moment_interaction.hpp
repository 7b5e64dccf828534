#pragma once
// Interaction matrices of the image moments (METHOD 3-4): dm_ij/dt = L_mij v for a probe twist v.
#include <Eigen/Core>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/moments.hpp"

namespace sonoservo {
inline namespace core {

using RowVector6d = Eigen::Matrix<double, 1, 6>;

/// Contour integrals xm_pq = ∮ x^p y^q Ky dx and ym_pq = ∮ x^p y^q Kx dy for p + q <= 4 (3.35).
struct ContourIntegrals {
  static constexpr int kMaxOrder = 4;
  double xm[kMaxOrder + 1][kMaxOrder + 1] = {};
  double ym[kMaxOrder + 1][kMaxOrder + 1] = {};
};

/// Kx, Ky of (3.28) from a surface normal (fx, fy, fz) in the probe frame.
inline Eigen::Vector2d normalToK(const Eigen::Vector3d& f) {
  const double in_plane = f.x() * f.x() + f.y() * f.y();
  return {f.x() * f.z() / in_plane, f.y() * f.z() / in_plane};
}

/// Trapezoid discretisation of (3.35) on a polygon with per-vertex normals (METHOD 4.1). Written as
/// Σ_k g_k (x_(k+1) - x_(k-1)) / 2, the same sum regrouped so one pass over the vertices suffices.
ContourIntegrals contourIntegrals(const Contour& ccw_contour);
/// The same with points and normals given separately (points may be shifted copies).
ContourIntegrals contourIntegrals(const std::vector<Eigen::Vector2d>& ccw_points,
                                  const std::vector<Eigen::Vector3d>& normals);

/// L_mij for i + j <= 3 (3.34), columns (vx, vy, vz, wx, wy, wz).
struct MomentInteraction {
  RowVector6d L[RawMoments::kMaxOrder + 1][RawMoments::kMaxOrder + 1];
  const RowVector6d& operator()(int i, int j) const { return L[i][j]; }
};

/// Rows (3.34) from the exact polygon moments (in-plane entries) and the contour integrals.
MomentInteraction momentInteraction(const RawMoments& moments, const ContourIntegrals& integrals);

/// Convenience: orients nothing, validates nothing; contour must be CCW with normals.
MomentInteraction momentInteraction(const Contour& ccw_contour);

}  // namespace core
}  // namespace sonoservo
