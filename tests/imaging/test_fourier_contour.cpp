// The polar Fourier contour: closed-form area and analytic tangents against numerical truth.
#include <gtest/gtest.h>

#include "ellipsoid_truth.hpp"
#include "sonoservo/imaging/fourier_contour.hpp"
#include "sonoservo/imaging/polar_resampling.hpp"

namespace sonoservo::imaging {
namespace {

FourierContour wobbly() {
  Eigen::VectorXd c(7);
  c << 0.01, 0.001, -0.0005, 0.0008, 0.0003, -0.0002, 0.0004;
  return {Eigen::Vector2d(0.002, 0.03), c};
}

TEST(FourierContour, AreaMatchesTheDensePolygon) {
  const auto f = wobbly();
  EXPECT_NEAR(f.area(), testing::shoelace(f.samplePoints(20000)), 1e-10);
  EXPECT_GT(testing::shoelace(f.samplePoints(100)), 0.0);  // counter-clockwise in probe (x, y)
}

TEST(FourierContour, TangentIsTheDerivativeOfThePoint) {
  const auto f = wobbly();
  for (double theta : {0.0, 0.7, 2.0, 4.5}) {
    const double h = 1e-6;
    const Eigen::Vector2d numeric = (f.point(theta + h) - f.point(theta - h)) / (2 * h);
    EXPECT_TRUE(f.tangent(theta).isApprox(numeric, 1e-6)) << theta;
  }
}

TEST(FourierContour, CentroidMatchesThePolygonCentroid) {
  const auto f = wobbly();
  EXPECT_TRUE(f.centroid(2048).isApprox(polygonCentroid(f.samplePoints(20000)), 1e-8));
}

TEST(FourierContour, RecentringBySmallShiftsKeepsTheCurve) {
  // About a new centre the curve needs more harmonics; for the small per-frame shifts the snake
  // makes (a fraction of a millimetre) the truncation stays at the micrometre level.
  const auto f = wobbly();
  const auto g = f.recentred(f.centre() + Eigen::Vector2d(3e-4, -2e-4));
  for (double theta = 0; theta < 6.28; theta += 0.3) {
    // every point of g lies on f: compare radially about f's centre
    const Eigen::Vector2d p = g.point(theta) - f.centre();
    EXPECT_NEAR(p.norm(), f.radius(std::atan2(p.y(), p.x())), 4e-5);  // < half a 0.1 mm pixel
  }
}

TEST(FourierContour, FitRecoversKnownCoefficients) {
  const auto f = wobbly();
  std::vector<double> theta, r, w;
  for (int i = 0; i < 64; ++i) {
    theta.push_back(2 * M_PI * i / 64);
    r.push_back(f.radius(theta.back()));
    w.push_back(1.0);
  }
  const Eigen::VectorXd x = fitFourierRadius(theta, r, w, 3, 0.0, {}, 0.0);
  EXPECT_TRUE(x.isApprox(f.coefficients(), 1e-9));
  EXPECT_THROW(FourierContour(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(PolarResampling, PutsPointsOnTheUniformRaysOfAnEllipse) {
  testing::EllipseSection e;
  e.centre = Eigen::Vector2d(0.001, 0.02);
  e.axes = Eigen::Rotation2Dd(0.4).toRotationMatrix();
  e.semi = Eigen::Vector2d(0.01, 0.006);
  const auto pts = resamplePolar(e.dense(4000), polygonCentroid(e.dense(4000)), 400);
  ASSERT_EQ(pts.size(), 400U);
  const Eigen::Vector2d c = polygonCentroid(e.dense(4000));
  EXPECT_NEAR(pts[0].y(), c.y(), 1e-12);  // P1 on the +X ray
  EXPECT_GT(pts[0].x(), c.x());
  EXPECT_LT(testing::compare(pts, e).max, 3e-6);  // the oracle's own resolution is ~1.3 um
  EXPECT_THROW(resamplePolar(e.dense(100), Eigen::Vector2d(1.0, 1.0), 10), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::imaging
