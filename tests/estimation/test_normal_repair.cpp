// The two repairs between the estimators and the interaction matrix (issue #3, unions): side-median
// replacement of inconsistent normals (METHOD 12.1) and the normals carried back from the polar
// resampling to the vertices of the delivered contour.
#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/estimation/model_free_normals.hpp"
#include "sonoservo/estimation/normal_outliers.hpp"

namespace sonoservo::estimation {
namespace {

// Unit normals of a circle section of a cone: in-plane outward part plus a constant z tilt.
Eigen::Matrix3Xd coneNormals(int count, double tilt) {
  Eigen::Matrix3Xd n(3, count);
  for (int i = 0; i < count; ++i) {
    const double t = 2 * M_PI * i / count;
    n.col(i) = Eigen::Vector3d(std::cos(t), std::sin(t), tilt).normalized();
  }
  return n;
}

TEST(NormalOutliers, IsolatedWrongNormalsAreReplacedBySideMedians) {
  Eigen::Matrix3Xd n = coneNormals(400, 0.3);
  const Eigen::Matrix3Xd truth = n;
  n.col(17) = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();  // almost along Z: a huge |K|
  n.col(18) = Eigen::Vector3d(-0.2, 0.3, 0.9).normalized();
  n.col(250) = -truth.col(250);
  EXPECT_EQ(replaceNormalOutliers(n, {}), 3);
  for (int i : {17, 18, 250}) EXPECT_LT(std::acos(std::min(1.0, n.col(i).dot(truth.col(i)))), 0.05) << i;
}

TEST(NormalOutliers, TrueCornersAndSmoothFieldsAreKept) {
  // Two surfaces meeting at a corner at index 200: each side agrees with its own neighbours.
  Eigen::Matrix3Xd n = coneNormals(400, 0.3);
  for (int i = 200; i < 400; ++i) n.col(i) = Eigen::Vector3d(n(0, i), n(1, i), -1.2).normalized();
  const Eigen::Matrix3Xd before = n;
  EXPECT_EQ(replaceNormalOutliers(n, {}), 0);
  EXPECT_TRUE(n.isApprox(before));
  NormalOutlierOptions off;
  off.max_angle = 0.0;
  n.col(5) = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(replaceNormalOutliers(n, off), 0);  // disabled
  EXPECT_THROW((NormalOutlierOptions{-0.1, 5}.validate()), std::invalid_argument);
  EXPECT_THROW((NormalOutlierOptions{0.3, 0}.validate()), std::invalid_argument);
}

TEST(NormalsAtContourVertices, InterpolatesInThePolarAngle) {
  ModelFreeResult r;
  r.centroid = Eigen::Vector2d(0.01, -0.02);
  const int count = 8;
  for (int i = 0; i < count; ++i) {
    const double t = 2 * M_PI * i / count;
    r.normals.push_back(Eigen::Vector3d(std::cos(t), std::sin(t), 0.5 * i).normalized());
  }
  // A vertex on ray 3, one halfway between rays 7 and 0 (wrapping), one on ray 1.
  const auto on = [&](double angle, double radius) {
    return Eigen::Vector2d(r.centroid + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  };
  const std::vector<Eigen::Vector2d> vertices = {on(3 * M_PI / 4, 0.02), on(15 * M_PI / 8, 0.01), on(M_PI / 4, 0.03)};
  const auto n = normalsAtContourVertices(r, vertices);
  ASSERT_EQ(n.size(), 3u);
  EXPECT_LT((n[0] - r.normals[3]).norm(), 1e-9);
  EXPECT_LT((n[1] - (r.normals[7] + r.normals[0]).normalized()).norm(), 1e-9);
  EXPECT_LT((n[2] - r.normals[1]).norm(), 1e-9);
  EXPECT_TRUE(normalsAtContourVertices(ModelFreeResult{}, vertices)[0].isZero());  // no normals: zeros
}

}  // namespace
}  // namespace sonoservo::estimation
