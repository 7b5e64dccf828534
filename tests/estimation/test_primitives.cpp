// Estimators on the geometric primitives of thesis section 4.4.1-4.4.3 (SCENARIOS E1-E3):
// same-index points are where a known 3-D line, curve or surface meets the moving image plane.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <random>

#include "ellipsoid_section.hpp"
#include "sonoservo/estimation/normal_estimator.hpp"

namespace sonoservo::estimation {
namespace {

using testing::angleBetween;

constexpr double kPeriod = 0.04;  // METHOD 0

// A 3-D curve P(z) = (x(z), y(z), z) in {Ri} and its tangent dP/dz.
struct SpaceCurve {
  std::function<Eigen::Vector3d(double)> at;
  std::function<Eigen::Vector3d(double)> tangent;
};

// Where the curve pierces the image plane {z_s = 0} of initial_T_probe (Newton on z).
Eigen::Vector3d piercing(const SpaceCurve& curve, const Pose& initial_T_probe, double z_guess) {
  const Eigen::Vector3d normal = initial_T_probe.rotation.col(2), origin = initial_T_probe.translation;
  double z = z_guess;
  for (int it = 0; it < 50; ++it) {
    const double f = normal.dot(curve.at(z) - origin), df = normal.dot(curve.tangent(z));
    z -= f / df;
    if (std::abs(f) < 1e-15) break;
  }
  return curve.at(z);
}

SpaceCurve straightLine(const Eigen::Vector3d& point, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction / direction.z();
  return {[=](double z) { return Eigen::Vector3d(point + (z - point.z()) * d); }, [=](double) { return d; }};
}

// (4.12) with Theta in metres: x = e2 z^2 + e1 z + e0.
SpaceCurve parabola(double e2, double t2, double e1, double t1, double e0, double t0) {
  return {[=](double z) { return Eigen::Vector3d(e2 * z * z + e1 * z + e0, t2 * z * z + t1 * z + t0, z); },
          [=](double z) { return Eigen::Vector3d(2 * e2 * z + e1, 2 * t2 * z + t1, 1.0); }};
}

// Runs one estimator over L curves (one per index) for `frames` frames of a constant twist and
// returns the worst angle (deg) between estimated and true 3-D tangents at each frame.
std::vector<double> trackCurves(NormalEstimator& estimator, const std::vector<SpaceCurve>& curves, const Twist& twist,
                                int frames, double noise) {
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Pose initial_T_probe = Pose::identity();
  std::vector<double> worst;
  const Eigen::Index count = static_cast<Eigen::Index>(curves.size());
  std::vector<double> z(curves.size(), 0.0);
  for (int k = 0; k < frames; ++k) {
    EstimationFrame frame;
    frame.points_initial.resize(3, count);
    frame.image_tangents = Eigen::Matrix2Xd::Zero(2, count);
    frame.image_tangents.row(0).setOnes();  // irrelevant for the 3-D tangent compared here
    frame.probe_R_initial = initial_T_probe.rotation.transpose();
    std::vector<Eigen::Vector3d> truth;
    for (Eigen::Index i = 0; i < count; ++i) {
      const Eigen::Vector3d p = piercing(curves[i], initial_T_probe, z[i]);
      z[i] = p.z();
      truth.push_back(curves[i].tangent(p.z()));
      // Noise on the image coordinates (x_s, y_s), as a tracker would deliver it.
      const Eigen::Vector3d in_plane_noise = initial_T_probe.rotation * Eigen::Vector3d(gauss(rng), gauss(rng), 0.0);
      frame.points_initial.col(i) = p + noise * in_plane_noise;
    }
    estimator.update(frame);
    double frame_worst = 0.0;
    for (Eigen::Index i = 0; i < count; ++i)
      frame_worst = std::max(frame_worst, angleBetween(estimator.initialFrameDirections().col(i), truth[i]));
    worst.push_back(frame_worst * 180.0 / M_PI);
    initial_T_probe = applyBodyTwist(initial_T_probe, twist, kPeriod);
  }
  return worst;
}

std::vector<SpaceCurve> threeLines() {
  // E1: three lines; the third is close to parallel to the image plane (slow, per the thesis).
  return {straightLine({0.01, 0.03, 0.0}, {0.2, -0.3, 1.0}), straightLine({-0.01, 0.04, 0.0}, {-0.5, 0.1, 1.0}),
          straightLine({0.0, 0.05, 0.0}, {2.5, 1.0, 1.0})};
}

Twist e1Twist() {  // SCENARIOS E1 direction, scaled to a few mm/s, plus a little rotation
  Twist v;
  v << -0.007, -0.004, -0.003, 0.01, 0.02, 0.0;
  return v;
}

TEST(Primitives, StraightLinesRlsOnlyConvergeWithin50Frames) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::StraightLine);
  p.start_up = StartUp::RecursiveOnly;  // E1: RLS only, beta 0.8, f0 1e5
  p.beta = 0.8;
  p.f0 = 1e5;
  auto estimator = makeNormalEstimator(Method::StraightLine, p, 3);
  const std::vector<double> worst = trackCurves(*estimator, threeLines(), e1Twist(), 50, 0.0);
  std::printf("[lines] RLS only: worst tangent error %.2e deg at frame 10, %.2e at 50\n", worst[9], worst.back());
  EXPECT_LT(worst.back(), 1e-5);  // acos resolution is ~1e-6 deg
}

TEST(Primitives, StraightLinesSlsThenRlsExactAfterStartUp) {
  auto estimator = makeNormalEstimator(Method::StraightLine, EstimatorParameters::defaultsFor(Method::StraightLine), 3);
  const std::vector<double> worst = trackCurves(*estimator, threeLines(), e1Twist(), 30, 0.0);
  EXPECT_LT(worst[9], 1e-5);      // exact after the 10-frame SLS window
  EXPECT_LT(worst.back(), 1e-5);  // acos resolution is ~1e-6 deg
}

TEST(Primitives, StraightLinesWithNoise) {
  auto estimator = makeNormalEstimator(Method::StraightLine, EstimatorParameters::defaultsFor(Method::StraightLine), 3);
  Twist fast = e1Twist();
  fast(2) = -0.01;  // more out-of-plane motion so that the z span beats the 0.4 mm noise
  const std::vector<double> worst = trackCurves(*estimator, threeLines(), fast, 200, 4e-4);
  std::printf("[lines] noisy: worst tangent error %.2f deg at frame 200\n", worst.back());
  EXPECT_LT(worst.back(), 3.0);
}

std::vector<SpaceCurve> e2Curves() {
  // E2's curve, Theta = (2, 1.5, 0.3, 0.5, 0.4, 0.2) in cm, converted to metres (UNITS.md):
  // eta2 [1/length] x 100, eta1 unchanged, eta0 [length] / 100; and two variants.
  return {parabola(200, 150, 0.3, 0.5, 0.004, 0.002), parabola(-100, 50, -0.2, 0.4, 0.01, 0.03),
          parabola(80, -120, 0.6, -0.1, -0.01, 0.04)};
}

TEST(Primitives, CurvedLinesTangentConvergesThoughParametersNeedNot) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::CurvedLine);
  auto estimator = makeNormalEstimator(Method::CurvedLine, p, 3);
  Twist v = e1Twist();
  const std::vector<double> worst = trackCurves(*estimator, e2Curves(), v, 200, 0.0);
  std::printf("[curves] worst tangent error %.2e deg at frame 21, %.2e at 200\n", worst[20], worst.back());
  EXPECT_LT(worst[20], 1e-3);
  EXPECT_LT(worst.back(), 1e-3);
}

TEST(Primitives, CurvedLinesWithNoise) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::CurvedLine);
  p.beta = 0.95;  // SCENARIOS N7
  auto estimator = makeNormalEstimator(Method::CurvedLine, p, 3);
  Twist fast = e1Twist();
  fast(2) = -0.01;
  const std::vector<double> worst = trackCurves(*estimator, e2Curves(), fast, 200, 4e-4);
  std::printf("[curves] noisy: worst tangent error %.2f deg at frame 200\n", worst.back());
  EXPECT_LT(worst.back(), 3.0);
}

TEST(Primitives, KalmanOnCurvedLines) {
  auto estimator = makeNormalEstimator(Method::Kalman, EstimatorParameters::defaultsFor(Method::Kalman), 3);
  const std::vector<double> worst = trackCurves(*estimator, e2Curves(), e1Twist(), 200, 0.0);
  std::printf("[curves] kalman: worst tangent error %.2e deg at frame 200\n", worst.back());
  EXPECT_LT(worst.back(), 0.1);
}

// E3: quadric patch (4.18) with the thesis's Theta in cm^-2 / cm^-1; the probe translates along
// its Z axis with the image plane parallel to the {Ri} X-Y plane. Each section is the conic
// g20 x^2 + g02 y^2 + g11 xy + g10 x + g01 y = 1 - g00 z, sampled at uniform polar angles.
struct QuadricPatch {
  Eigen::Matrix<double, 6, 1> g;  // in metres: (g20, g02, g11) x 1e4, (g10, g01, g00) x 1e2
  Eigen::Vector3d gradient(const Eigen::Vector3d& p) const {
    return {2 * g(0) * p.x() + g(2) * p.y() + g(3), 2 * g(1) * p.y() + g(2) * p.x() + g(4), g(5)};
  }
  // Section at height z: conic (p - c)^T A (p - c) = kappa.
  EstimationFrame section(double z, int count, double noise, std::mt19937& rng) const {
    Eigen::Matrix2d A;
    A << g(0), g(2) / 2, g(2) / 2, g(1);
    const Eigen::Vector2d b(g(3), g(4));
    const Eigen::Vector2d c = -0.5 * A.ldlt().solve(b);
    const double kappa = 1.0 - g(5) * z + c.dot(A * c);
    std::normal_distribution<double> gauss(0.0, 1.0);
    EstimationFrame frame;
    frame.points_initial.resize(3, count);
    frame.image_tangents.resize(2, count);
    for (int i = 0; i < count; ++i) {
      const double theta = 2 * M_PI * i / count;
      const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
      const Eigen::Vector2d p = c + std::sqrt(kappa / u.dot(A * u)) * u;
      frame.points_initial.col(i) = Eigen::Vector3d(p.x() + noise * gauss(rng), p.y() + noise * gauss(rng), z);
      const Eigen::Vector2d grad = 2 * A * (p - c);
      frame.image_tangents.col(i) = Eigen::Vector2d(-grad.y(), grad.x()).normalized();
    }
    frame.probe_R_initial.setIdentity();
    return frame;
  }
};

double quadricRun(StartUp start_up, double beta, int frames, double noise) {
  QuadricPatch patch;
  patch.g << 0.09e4, 0.07e4, 0.04e4, 0.02e2, 0.01e2, 0.05e2;
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::Quadric);  // E3: beta 1, f0 1e2, eps0 1e-20
  p.start_up = start_up;
  p.beta = beta;
  auto estimator = makeNormalEstimator(Method::Quadric, p, 400);
  std::mt19937 rng(5);
  const double speed = 0.01;  // m/s along Z (n.g. in the thesis)
  double worst = 0.0;
  for (int k = 0; k < frames; ++k) {
    const double z = speed * kPeriod * k;
    const EstimationFrame frame = patch.section(z, 400, noise, rng);
    estimator->update(frame);
    if (k == frames - 1)
      for (int i = 0; i < 400; ++i) {
        const Eigen::Vector3d exact = frame.points_initial.col(i);
        worst = std::max(worst, angleBetween(estimator->normals().col(i), patch.gradient(exact)));
      }
  }
  return worst * 180.0 / M_PI;
}

TEST(Primitives, QuadricPatchSlsOnlyAndSlsThenRlsAreExact) {
  const double sls_only = quadricRun(StartUp::SlsOnly, 1.0, 40, 0.0);
  const double sls_rls = quadricRun(StartUp::SlsThenRecursive, 1.0, 40, 0.0);
  std::printf("[quadric] worst normal error: SLS only %.2e deg, SLS->RLS %.2e deg\n", sls_only, sls_rls);
  EXPECT_LT(sls_only, 1e-4);
  EXPECT_LT(sls_rls, 1e-4);
  // E3's third run: RLS only, from Theta = 0 and F = f0 I, is poor (the thesis: elevation errors
  // 1e-1 to 1e0): measured 1.2e-2 deg worst against 1.2e-6 deg, 9.9e3 times the exact start-ups.
  const double rls_only = quadricRun(StartUp::RecursiveOnly, 1.0, 40, 0.0);
  std::printf("[quadric] worst normal error: RLS only %.2e deg\n", rls_only);
  EXPECT_GT(rls_only, 5e3 * std::max(sls_only, sls_rls));
}

TEST(Primitives, QuadricPatchWithNoiseIsPoor) {
  // The thesis finds the quadric "not satisfactory" under noise (N11, N12): only a loose bound.
  const double noisy = quadricRun(StartUp::SlsThenRecursive, 1.0, 100, 4e-4);
  std::printf("[quadric] noisy: worst normal error %.2f deg\n", noisy);
  EXPECT_LT(noisy, 20.0);
  EXPECT_GT(noisy, quadricRun(StartUp::SlsThenRecursive, 1.0, 100, 0.0));
}

}  // namespace
}  // namespace sonoservo::estimation
