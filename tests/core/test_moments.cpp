#include <gtest/gtest.h>

#include <random>

#include "ellipse_fixture.hpp"
#include "sonoservo/core/features.hpp"
#include "sonoservo/core/moments.hpp"

namespace sonoservo {
namespace {

TEST(PolygonMoments, UnitSquareIsExact) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const RawMoments m = polygonMoments(square);
  EXPECT_DOUBLE_EQ(m(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(m(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(m(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(m(2, 0), 1.0 / 3);
  EXPECT_DOUBLE_EQ(m(1, 1), 0.25);
  EXPECT_DOUBLE_EQ(m(3, 0), 0.25);
  EXPECT_DOUBLE_EQ(m(2, 1), 1.0 / 6);
}

TEST(PolygonMoments, RightTriangleIsExact) {
  // ∬ x^i y^j over 0<=y<=1-x: m21 = 1/360*... checked against the general beta-function form
  // i! j! / (i+j+2)!.
  const std::vector<Eigen::Vector2d> tri = {{0, 0}, {1, 0}, {0, 1}};
  const RawMoments m = polygonMoments(tri);
  auto exact = [](int i, int j) {
    double num = 1, den = 1;
    for (int k = 2; k <= i; ++k) num *= k;
    for (int k = 2; k <= j; ++k) num *= k;
    for (int k = 2; k <= i + j + 2; ++k) den *= k;
    return num / den;
  };
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; i + j <= 3; ++j) EXPECT_NEAR(m(i, j), exact(i, j), 1e-16) << i << j;
}

TEST(PolygonMoments, ClockwiseOrderNegatesEveryMoment) {
  std::vector<Eigen::Vector2d> square = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_DOUBLE_EQ(polygonMoments(square)(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(polygonMoments(square)(2, 1), -1.0 / 6);
}

TEST(PolygonMoments, ExplicitFormulasMatchGeneralFormulaOnRandomStar) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> r(0.5, 1.5);
  std::vector<Eigen::Vector2d> star;
  for (int k = 0; k < 37; ++k) {
    const double t = 2 * std::numbers::pi * k / 37, rad = r(rng) * 0.02;
    star.emplace_back(0.013 + rad * std::cos(t), -0.004 + rad * std::sin(t));
  }
  const RawMoments m = polygonMoments(star);
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; i + j <= 3; ++j)
      EXPECT_NEAR(m(i, j), polygonMoment(star, i, j), 2e-14 * std::abs(m(0, 0)) * std::pow(0.03, i + j)) << i << j;
  // The general formula also reaches order 4 and beyond.
  EXPECT_GT(std::abs(polygonMoment(star, 4, 0)), 0.0);
}

TEST(PolygonMoments, EllipseSamplingConvergesAsInverseSquare) {
  const test::Ellipse e{0.031, -0.012, 0.02, 0.012, 0.6};
  const RawMoments exact = e.exactMoments();
  double previous = 0;
  for (int n : {100, 400, 1600, 6400}) {
    const double err = test::scaledMomentDifference(polygonMoments(e.sample(n, 0.3)), exact, e.A);
    // Inscribed polygon: O(n^-2); METHOD 13.1 quotes 1.1e-3 at 100 points for its own scaling.
    EXPECT_LT(err, 4e-3 * std::pow(100.0 / n, 2)) << n;
    if (previous > 0) {
      EXPECT_NEAR(previous / err, 16.0, 1.0) << n;
    }
    previous = err;
  }
}

TEST(CentralMoments, MatchEllipseClosedForm) {
  const test::Ellipse e{0.2, 0.1, 0.02, 0.012, -0.4};  // far from the origin: cancellation-prone
  const SectionFeatures f = computeSectionFeatures(Contour{e.sample(6400), {}});
  const double a = std::numbers::pi * e.A * e.B;
  EXPECT_NEAR(f.central.xg, e.cx, 1e-12);
  EXPECT_NEAR(f.central.yg, e.cy, 1e-12);
  const double p20 = a * e.A * e.A / 4, p02 = a * e.B * e.B / 4;
  EXPECT_NEAR(f.central(2, 0) + f.central(0, 2), p20 + p02, 1e-6 * (p20 + p02));
  EXPECT_NEAR(f.central(3, 0), 0.0, 1e-12 * a * std::pow(e.A, 3));
  EXPECT_NEAR(f.central(1, 2), 0.0, 1e-12 * a * std::pow(e.A, 3));
}

}  // namespace
}  // namespace sonoservo
