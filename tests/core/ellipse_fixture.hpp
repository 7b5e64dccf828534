#pragma once
// Sampled ellipses with their exact moments, shared by the core tests.
#include <cmath>
#include <numbers>
#include <vector>

#include "sonoservo/core/moments.hpp"

namespace sonoservo::test {

struct Ellipse {
  double cx, cy, A, B, theta;  // centre, semi-axes (A >= B), orientation of the A axis

  std::vector<Eigen::Vector2d> sample(int n, double phase = 0.0, bool clockwise = false) const {
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k < n; ++k) {
      const double t = phase + (clockwise ? -1 : 1) * 2 * std::numbers::pi * k / n;
      const double u = A * std::cos(t), v = B * std::sin(t);
      pts.emplace_back(cx + std::cos(theta) * u - std::sin(theta) * v, cy + std::sin(theta) * u + std::cos(theta) * v);
    }
    return pts;
  }
  // Exact moments of the smooth ellipse: principal central moments rotated, then shifted.
  RawMoments exactMoments() const {
    const double a = std::numbers::pi * A * B;
    const double p20 = a * A * A / 4, p02 = a * B * B / 4, c = std::cos(theta), s = std::sin(theta);
    double mu[4][4] = {};
    mu[0][0] = a;
    mu[2][0] = c * c * p20 + s * s * p02;
    mu[0][2] = s * s * p20 + c * c * p02;
    mu[1][1] = c * s * (p20 - p02);
    RawMoments r;
    for (int p = 0; p <= 3; ++p)
      for (int q = 0; p + q <= 3; ++q) {
        double m = 0;
        for (int k = 0; k <= p; ++k)
          for (int l = 0; l <= q; ++l)
            m += binomial(p, k) * binomial(q, l) * std::pow(cx, p - k) * std::pow(cy, q - l) * mu[k][l];
        r.m[p][q] = m;
      }
    return r;
  }
};

// max over i+j<=3 of |a_ij - b_ij| / scale_ij, where scale_ij = a * L^(i+j) makes moments comparable.
inline double scaledMomentDifference(const RawMoments& a, const RawMoments& b, double length) {
  double worst = 0;
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; i + j <= 3; ++j)
      worst = std::max(worst, std::abs(a.m[i][j] - b.m[i][j]) / (std::abs(b.m[0][0]) * std::pow(length, i + j)));
  return worst;
}

}  // namespace sonoservo::test
