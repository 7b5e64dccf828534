// Contour resampling with index correspondence (METHOD 9.2), odometry (9.3) and image tangents (9.10, 12.2).
#include <gtest/gtest.h>

#include <random>

#include "ellipsoid_section.hpp"
#include "sonoservo/estimation/image_tangent.hpp"
#include "sonoservo/estimation/odometry.hpp"
#include "sonoservo/estimation/resampling.hpp"

namespace sonoservo::estimation {
namespace {

using testing::Ellipsoid;

double maxDistance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

TEST(Resampling, UniformPolarAnglesStartingOnPlusXCounterClockwise) {
  const Ellipsoid ellipsoid;
  const Pose pose = testing::ellipsoidStartPose();
  const ResampledContour r = resampleContour(ellipsoid.section(pose, 517), {});
  ASSERT_EQ(r.size(), 400u);
  EXPECT_TRUE(r.star_shaped);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Eigen::Vector2d d = r.points[i] - r.centroid;
    double angle = std::atan2(d.y(), d.x());
    if (angle < -1e-12) angle += 2 * M_PI;
    EXPECT_NEAR(angle, 2 * M_PI * i / 400.0, 1e-12) << "index " << i;
  }
  EXPECT_NEAR(r.points[0].y(), r.centroid.y(), 1e-15);
  EXPECT_GT(r.points[0].x(), r.centroid.x());
}

TEST(Resampling, PointsLieOnTheTrueSectionAndCentroidMatchesClosedForm) {
  const Ellipsoid ellipsoid;
  const Pose pose = testing::ellipsoidStartPose();
  const Ellipsoid::Conic conic = ellipsoid.conic(pose);
  const ResampledContour r = resampleContour(ellipsoid.section(pose, 4000), {});
  // Chord sag of an irregular 4000-gon of this ~1-2.5 cm section is ~1e-8 m.
  EXPECT_LT((r.centroid - conic.centre).norm(), 5e-8);
  for (const Eigen::Vector2d& p : r.points) {
    const Eigen::Vector2d d = p - conic.centre;
    EXPECT_NEAR(d.dot(conic.Q2 * d) / conic.kappa, 1.0, 1e-5);
  }
}

TEST(Resampling, InvariantToStartIndexOrientationAndPointCount) {
  const Ellipsoid ellipsoid;
  const Pose pose = testing::ellipsoidStartPose();
  const ResampledContour reference = resampleContour(ellipsoid.section(pose, 1000, 0.37), {});
  Contour shifted = ellipsoid.section(pose, 1000, 0.37);
  std::rotate(shifted.points.begin(), shifted.points.begin() + 313, shifted.points.end());
  std::rotate(shifted.normals.begin(), shifted.normals.begin() + 313, shifted.normals.end());
  EXPECT_LT(maxDistance(resampleContour(shifted, {}).points, reference.points), 1e-15);
  const ResampledContour reversed = resampleContour(ellipsoid.section(pose, 1000, 0.37, false), {});
  EXPECT_LT(maxDistance(reversed.points, reference.points), 1e-15);
  // Other vertex counts and starts differ only by the chord sag (~r (2 pi / n)^2 / 8).
  EXPECT_LT(maxDistance(resampleContour(ellipsoid.section(pose, 517, 2.1), {}).points, reference.points), 5e-6);
  EXPECT_LT(maxDistance(resampleContour(ellipsoid.section(pose, 3001, -1.0, false), {}).points, reference.points),
            5e-6);
}

TEST(Resampling, InterpolatesInputNormals) {
  const Ellipsoid ellipsoid;
  const Pose pose = testing::ellipsoidStartPose();
  const ResampledContour r = resampleContour(ellipsoid.section(pose, 517), {});
  ASSERT_EQ(r.normals.size(), r.points.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    EXPECT_LT(testing::angleBetween(r.normals[i], ellipsoid.normalAt(pose, r.points[i])), 2e-3) << i;
  EXPECT_TRUE(resampleContour(Contour{ellipsoid.section(pose, 50).points, {}}, {}).normals.empty());
}

// A 4 cm square with a hook-shaped slot cut from its top edge (down at x in [0.3, 0.6] cm, then
// a channel to the right at y in [1, 1.3] cm): rays through the channel cross the contour three
// times, so the section is not star-shaped about its centroid.
Contour squareWithSlot() {
  const std::vector<Eigen::Vector2d> cm = {{-2, -2},   {2, -2},    {2, 2},     {0.6, 2}, {0.6, 1.3},
                                           {1.5, 1.3}, {1.5, 1.0}, {0.3, 1.0}, {0.3, 2}, {-2, 2}};
  Contour c;
  for (const Eigen::Vector2d& p : cm) c.points.push_back(0.01 * p);
  return c;
}

TEST(Resampling, ReportsNonStarShapedAndTakesOutermostCrossing) {
  const ResampledContour r = resampleContour(squareWithSlot(), {});
  EXPECT_FALSE(r.star_shaped);
  // Rays above the channel must end on the outer top edge y = 0.02, not on the channel walls.
  int through_slot = 0;
  for (const Eigen::Vector2d& p : r.points)
    if (p.x() > 0.0061 && p.x() < 0.0149 && p.y() > 0.0) {
      ++through_slot;
      EXPECT_NEAR(p.y(), 0.02, 1e-12);
    }
  EXPECT_GT(through_slot, 0);
  // A plain square is star-shaped.
  Contour square;
  for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    square.points.push_back(0.01 * p);
  EXPECT_TRUE(resampleContour(square, {}).star_shaped);
}

TEST(Resampling, RejectsBadInputWithClearErrors) {
  const Ellipsoid ellipsoid;
  Contour contour = ellipsoid.section(testing::ellipsoidStartPose(), 100);
  Contour nan_point = contour;
  nan_point.points[17].x() = std::nan("");
  EXPECT_THROW(resampleContour(nan_point, {}), InvalidContour);
  Contour nan_normal = contour;
  nan_normal.normals[3].z() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(resampleContour(nan_normal, {}), InvalidContour);
  Contour wrong_normals = contour;
  wrong_normals.normals.pop_back();
  EXPECT_THROW(resampleContour(wrong_normals, {}), InvalidContour);
  EXPECT_THROW(resampleContour(Contour{}, {}), InvalidContour);
  EXPECT_THROW(resampleContour(Contour{{{0, 0}, {0.01, 0}}, {}}, {}), InvalidContour);
  EXPECT_THROW(resampleContour(Contour{{{0, 0}, {0.01, 0}, {0.02, 0}}, {}}, {}), InvalidContour);  // zero area
  try {
    resampleContour(nan_point, {});
  } catch (const InvalidContour& e) {
    EXPECT_NE(std::string(e.what()).find("point 17"), std::string::npos) << e.what();
  }
  ResamplingOptions bad;
  bad.point_count = 2;
  EXPECT_THROW(resampleContour(contour, bad), std::invalid_argument);
}

TEST(ImageTangent, CentralDifferenceIsPerpendicularToRadiusOnCircle) {
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i < 400; ++i)
    circle.emplace_back(0.02 * std::cos(2 * M_PI * i / 400), 0.02 * std::sin(2 * M_PI * i / 400));
  const auto tangents = centralDifferenceTangents(circle);
  for (int i = 0; i < 400; ++i) {
    EXPECT_NEAR(tangents[i].dot(circle[i].normalized()), 0.0, 1e-12);
    EXPECT_GT(circle[i].x() * tangents[i].y() - circle[i].y() * tangents[i].x(), 0.0);  // counter-clockwise
  }
}

TEST(ImageTangent, FourierSmoothingBeatsCentralDifferenceUnderNoise) {
  // Ellipse r(theta) sampled at uniform angles, 0.4 mm radial noise (METHOD 12.2).
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 4e-4);
  std::vector<Eigen::Vector2d> noisy, exact_tangent;
  const double a = 0.02, b = 0.012;
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * M_PI * i / 400;
    const Eigen::Vector2d u(std::cos(t), std::sin(t));
    const double r = 1.0 / std::sqrt(u.x() * u.x() / (a * a) + u.y() * u.y() / (b * b));
    noisy.push_back((r + noise(rng)) * u);
    const Eigen::Vector2d p = r * u;
    exact_tangent.push_back(Eigen::Vector2d(-p.y() * a * a / (b * b), p.x()).normalized());  // ⊥ gradient (x/a², y/b²)
  }
  auto meanError = [&](const std::vector<Eigen::Vector2d>& t) {
    double sum = 0.0;
    for (int i = 0; i < 400; ++i) sum += std::acos(std::min(1.0, t[i].dot(exact_tangent[i])));
    return sum / 400;
  };
  const double raw = meanError(centralDifferenceTangents(noisy));
  const double smooth = meanError(fourierSmoothedContour(noisy, Eigen::Vector2d::Zero(), 8).tangents);
  EXPECT_LT(smooth, raw / 5.0) << "raw " << raw << " smooth " << smooth;
  EXPECT_LT(smooth, 0.05);
  // Without noise the low-pass of a smooth curve is almost exact.
  std::vector<Eigen::Vector2d> clean;
  for (int i = 0; i < 400; ++i)
    clean.push_back(noisy[i].normalized() * (1.0 / std::sqrt(std::pow(noisy[i].normalized().x() / a, 2) +
                                                             std::pow(noisy[i].normalized().y() / b, 2))));
  EXPECT_LT(meanError(fourierSmoothedContour(clean, Eigen::Vector2d::Zero(), 32).tangents), 1e-6);
}

TEST(Odometry, PointsGoToTheFrozenInitialFrame) {
  InitialFrame initial;
  const Pose first = testing::ellipsoidStartPose();
  Vector6d later_v;
  later_v << 0.01, -0.03, 0.02, 0.3, 0.1, -0.2;
  const Pose later = Pose::fromVector(later_v);
  EXPECT_LT((initial.initialTProbe(first).translation).norm(), 1e-15);  // {Ri} := {Rs(t0)}
  const Pose i_T_s = initial.initialTProbe(later);
  EXPECT_LT((initial.worldTInitial().translation - first.translation).norm(), 1e-15);
  const Eigen::Vector2d image_point(0.004, 0.05);
  // Independent route: world point of the image point, then into the first probe frame.
  const Eigen::Vector3d world =
      later.rotation * Eigen::Vector3d(image_point.x(), image_point.y(), 0) + later.translation;
  const Eigen::Vector3d expected = first.rotation.transpose() * (world - first.translation);
  EXPECT_LT((imagePointsInInitialFrame({image_point}, i_T_s).col(0) - expected).norm(), 1e-15);
  Pose bad = later;
  bad.translation.x() = std::nan("");
  EXPECT_THROW(initial.initialTProbe(bad), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::estimation
