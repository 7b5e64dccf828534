#include "sonoservo/core/moments.hpp"

#include <cmath>

namespace sonoservo {
namespace {

// Binomial expansion Σ_k Σ_l C(p,k) C(q,l) dx^(p-k) dy^(q-l) m_kl for every p + q <= 3 (METHOD 5.2),
// with integer power tables instead of std::pow (this runs every frame).
RawMoments binomialShift(const RawMoments& m, double dx, double dy) {
  constexpr int N = RawMoments::kMaxOrder;
  double px[N + 1] = {1, dx, dx * dx, dx * dx * dx}, py[N + 1] = {1, dy, dy * dy, dy * dy * dy};
  constexpr double C[N + 1][N + 1] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  RawMoments r;
  for (int p = 0; p <= N; ++p)
    for (int q = 0; p + q <= N; ++q) {
      double sum = 0.0;
      for (int k = 0; k <= p; ++k)
        for (int l = 0; l <= q; ++l) sum += C[p][k] * C[q][l] * px[p - k] * py[q - l] * m.m[k][l];
      r.m[p][q] = sum;
    }
  return r;
}

}  // namespace

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

RawMoments polygonMoments(const std::vector<Eigen::Vector2d>& vertices) {
  // Explicit forms up to order 3 (METHOD 2.3); each edge contributes a signed triangle with the
  // origin. The formulas for m_ij and m_ji are mirror images, so they are evaluated as pairs
  // (x, y) / (y, x) in one SIMD lane each.
  using A2 = Eigen::Array2d;
  double s00 = 0, s11 = 0;
  A2 s1 = A2::Zero(), s2 = A2::Zero(), s3 = A2::Zero(), s21 = A2::Zero();
  const std::size_t n = vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = vertices[k];
    const Eigen::Vector2d& b = vertices[k + 1 == n ? 0 : k + 1];
    const double c = a.x() * b.y() - b.x() * a.y();
    const A2 P(a.x(), a.y()), P1(b.x(), b.y()), Q(a.y(), a.x()), Q1(b.y(), b.x());
    s00 += c;
    s1 += c * (P + P1);                                               // m10, m01
    const A2 PP = P * P, PP1 = P * P1, P1P1 = P1 * P1;
    s2 += c * (PP + PP1 + P1P1);                                      // m20, m02
    s3 += c * (PP * P + PP * P1 + P * P1P1 + P1P1 * P1);              // m30, m03
    s21 += c * (PP * (3 * Q + Q1) + 2 * PP1 * (Q + Q1) + P1P1 * (Q + 3 * Q1));  // m21, m12
    s11 += c * (2 * a.x() * a.y() + a.x() * b.y() + b.x() * a.y() + 2 * b.x() * b.y());
  }
  RawMoments r;
  r.m[0][0] = s00 / 2;
  r.m[1][0] = s1[0] / 6;
  r.m[0][1] = s1[1] / 6;
  r.m[2][0] = s2[0] / 12;
  r.m[0][2] = s2[1] / 12;
  r.m[1][1] = s11 / 24;
  r.m[3][0] = s3[0] / 20;
  r.m[0][3] = s3[1] / 20;
  r.m[2][1] = s21[0] / 60;
  r.m[1][2] = s21[1] / 60;
  return r;
}

double polygonMoment(const std::vector<Eigen::Vector2d>& vertices, int p, int q) {
  // General formula of METHOD 2.3.
  double factorial_ratio = 1.0;  // p! q! / (p+q+2)!
  for (int i = 2; i <= p; ++i) factorial_ratio *= i;
  for (int i = 2; i <= q; ++i) factorial_ratio *= i;
  for (int i = 2; i <= p + q + 2; ++i) factorial_ratio /= i;
  const std::size_t n = vertices.size();
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = vertices[k];
    const Eigen::Vector2d& b = vertices[(k + 1) % n];
    const double c = a.x() * b.y() - b.x() * a.y();
    double inner = 0.0;
    for (int i = 0; i <= p; ++i)
      for (int j = 0; j <= q; ++j)
        inner += binomial(i + j, i) * binomial(p + q - i - j, q - j) * std::pow(a.x(), i) * std::pow(b.x(), p - i) *
                 std::pow(a.y(), j) * std::pow(b.y(), q - j);
    total += c * inner;
  }
  return factorial_ratio * total;
}

RawMoments shiftedMoments(const RawMoments& about_c, const Eigen::Vector2d& c) {
  return binomialShift(about_c, c.x(), c.y());
}

Eigen::Vector3d areaAndFirstMoments(const std::vector<Eigen::Vector2d>& v) {
  double s00 = 0, s10 = 0, s01 = 0;
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = v[k];
    const Eigen::Vector2d& b = v[k + 1 == n ? 0 : k + 1];
    const double c = a.x() * b.y() - b.x() * a.y();
    s00 += c;
    s10 += c * (a.x() + b.x());
    s01 += c * (a.y() + b.y());
  }
  return {s00 / 2, s10 / 6, s01 / 6};
}

CentralMoments centralMoments(const RawMoments& raw) {
  CentralMoments c;
  const double a = raw.area();
  c.xg = raw(1, 0) / a;
  c.yg = raw(0, 1) / a;
  const RawMoments mu = binomialShift(raw, -c.xg, -c.yg);  // mu_pq of METHOD 5.2
  for (int p = 0; p <= RawMoments::kMaxOrder; ++p)
    for (int q = 0; p + q <= RawMoments::kMaxOrder; ++q) c.mu[p][q] = mu.m[p][q];
  c.mu[1][0] = c.mu[0][1] = 0.0;  // exactly zero by definition; avoid round-off residue
  return c;
}

}  // namespace sonoservo
