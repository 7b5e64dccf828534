// The sampling must vary smoothly with the pose, so finite differences of moments of re-sliced
// sections give derivatives (the interaction-matrix tests rely on it). Checked against closed forms.
#include <gtest/gtest.h>

#include <array>
#include <numbers>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/conic_section.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom {
namespace {

using testing::poseOf;
using testing::signedAreaOf;

Twist axisTwist(int dof, double amount) {
  Twist twist = Twist::Zero();
  twist[dof] = amount;
  return twist;
}

double sectionArea(const Phantom& phantom, const Pose& probe, const SliceOptions& options) {
  return signedAreaOf(slice(phantom, probe, options).at(0).points);
}

TEST(SlicerSmoothness, SphereAreaDerivativeAlongZIsTwoPiTz) {
  const double radius = 0.02;
  Phantom phantom;
  phantom.add(makeSphere(radius, poseOf(0.003, 0.001, 0.006, 0, 0, 0)));
  const Pose probe = poseOf(0.0, 0.0, 0.0, 0.3, -0.2, 0.1);
  const double tz = probe.inverseTransform(phantom.shapes()[0]->pose().translation).z();
  const int points = 400;
  const double inscribed =
      points / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi / points);  // polygon / circle area
  for (double h : {1e-5, 1e-4}) {
    const double forward = sectionArea(phantom, applyBodyTwist(probe, axisTwist(2, h), 1.0), {.points = points});
    const double backward = sectionArea(phantom, applyBodyTwist(probe, axisTwist(2, -h), 1.0), {.points = points});
    // L_a = 2π tz [0, 0, 1, ...] (METHOD 8.1), times the constant inscribed-polygon factor.
    EXPECT_NEAR((forward - backward) / (2 * h) / (2 * std::numbers::pi * tz * inscribed), 1.0, 1e-7) << "h = " << h;
  }
}

TEST(SlicerSmoothness, EllipsoidAreaFiniteDifferencesMatchTheSmoothConic) {
  Phantom phantom;
  phantom.add(makeEllipsoid({0.01, 0.025, 0.04}, poseOf(0, 0, 0, 0.5, 0.3, -0.4)));
  const Shape& ellipsoid = *phantom.shapes()[0];
  const Pose probe = poseOf(0.001, -0.002, 0.0045, 0.1, 0.2, 0.05);
  auto rate = [&](int dof, double h, auto&& area_at) {
    return (area_at(applyBodyTwist(probe, axisTwist(dof, h), 1.0)) -
            area_at(applyBodyTwist(probe, axisTwist(dof, -h), 1.0))) /
           (2 * h);
  };
  auto exact_area = [&](const Pose& pose) { return conicSection(ellipsoid, pose).area(); };
  std::array<double, 6> exact_rates{};
  double row_scale = 0.0;
  for (int dof = 0; dof < 6; ++dof) {
    exact_rates[dof] = rate(dof, 1e-5, exact_area);
    row_scale = std::max(row_scale, std::abs(exact_rates[dof]));
  }
  for (bool fixed_centre : {false, true}) {
    SliceOptions options{.points = 400};
    if (fixed_centre) options.polar_centre = conicSection(ellipsoid, probe).centre;
    auto sampled_area = [&](const Pose& pose) { return sectionArea(phantom, pose, options); };
    for (int dof = 0; dof < 6; ++dof) {
      const double fine = rate(dof, 1e-5, sampled_area);
      // Same rate as the smooth section up to the O(1/L^2) polygon deficit (METHOD 13.2: 1e-3 at L = 400).
      EXPECT_NEAR(fine, exact_rates[dof], 1e-3 * row_scale) << "dof " << dof << " fixed centre " << fixed_centre;
      // Smooth sampling: halving the step changes the central difference by O(h^2) only; any jitter
      // of the vertices with the pose would show up here divided by h.
      EXPECT_NEAR(fine, rate(dof, 2e-5, sampled_area), 1e-7 * row_scale) << "dof " << dof;
    }
  }
}

TEST(SlicerSmoothness, RecentredCentroidFollowsTheConicCentreExactly) {
  // With even L about the centroid, the polygon's centroid is the conic's centre (central symmetry),
  // so their finite differences must agree to rounding, for every DOF: L_xg, L_yg rows.
  Phantom phantom;
  phantom.add(makeEllipsoid({0.01, 0.025, 0.04}, poseOf(0.002, 0, -0.001, -0.3, 0.6, 0.2)));
  const Shape& ellipsoid = *phantom.shapes()[0];
  const Pose probe = poseOf(0.0, 0.001, 0.003, 0.2, -0.1, 0.3);
  auto centroid = [&](const Pose& pose) {
    const std::vector<Eigen::Vector2d> points = slice(phantom, pose, {.points = 400}).at(0).points;
    double twice_area = 0.0;
    Eigen::Vector2d six_moment = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto& p = points[k];
      const auto& q = points[(k + 1) % points.size()];
      const double c = p.x() * q.y() - q.x() * p.y();
      twice_area += c;
      six_moment += c * (p + q);
    }
    return Eigen::Vector2d(six_moment / (3.0 * twice_area));  // METHOD 2.3: m10/m00, m01/m00
  };
  const double h = 1e-5;
  for (int dof = 0; dof < 6; ++dof) {
    const Pose plus = applyBodyTwist(probe, axisTwist(dof, h), 1.0);
    const Pose minus = applyBodyTwist(probe, axisTwist(dof, -h), 1.0);
    const Eigen::Vector2d sampled = (centroid(plus) - centroid(minus)) / (2 * h);
    const Eigen::Vector2d exact =
        (conicSection(ellipsoid, plus).centre - conicSection(ellipsoid, minus).centre) / (2 * h);
    EXPECT_LT((sampled - exact).norm(), 1e-10) << "dof " << dof;  // rates are O(1e-2..1) (m/m, m/rad)
  }
}

}  // namespace
}  // namespace sonoservo::phantom
