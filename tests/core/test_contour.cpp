#include <gtest/gtest.h>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/features.hpp"

namespace sonoservo {
namespace {

Contour square() { return Contour{{{0, 0}, {0.01, 0}, {0.01, 0.01}, {0, 0.01}}, {}}; }

std::string messageOf(const Contour& c) {
  try {
    validateContour(c);
  } catch (const InvalidContour& e) {
    return e.what();
  }
  return "";
}

TEST(Contour, BadContoursAreRejectedWithAClearMessage) {
  EXPECT_NE(messageOf(Contour{}).find("empty"), std::string::npos);
  EXPECT_NE(messageOf(Contour{{{0, 0}, {1, 1}}, {}}).find("at least 3"), std::string::npos);
  Contour nan = square();
  nan.points[2].x() = std::nan("");
  EXPECT_NE(messageOf(nan).find("not finite"), std::string::npos);
  const Contour bowtie{{{0, 0}, {0.01, 0.01}, {0.01, 0}, {0, 0.01}}, {}};
  EXPECT_NE(messageOf(bowtie).find("self-intersecting"), std::string::npos);
  const Contour flat{{{0, 0}, {0.01, 0}, {0.02, 0}}, {}};
  EXPECT_NE(messageOf(flat).find("zero area"), std::string::npos);
  Contour wrong_normals = square();
  wrong_normals.normals.assign(3, Eigen::Vector3d(1, 0, 0));
  EXPECT_NE(messageOf(wrong_normals).find("normals"), std::string::npos);
  Contour tangent = square();
  tangent.normals.assign(4, Eigen::Vector3d(1, 0, 0));
  tangent.normals[1] = Eigen::Vector3d(0, 0, 1);
  EXPECT_NE(messageOf(tangent).find("parallel"), std::string::npos);
  EXPECT_THROW(computeSectionFeatures(bowtie), InvalidContour);
}

TEST(Contour, SelfIntersectionDetectedInLargeContours) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < 1000; ++k) {
    const double t = 2 * M_PI * k / 1000;
    pts.emplace_back(std::cos(t), std::sin(t));
  }
  EXPECT_FALSE(isSelfIntersecting(pts));
  std::swap(pts[100], pts[600]);
  EXPECT_TRUE(isSelfIntersecting(pts));
}

TEST(Contour, DuplicatedCornerVerticesAreAccepted) {
  // A corner emitted twice (one normal per side) is a zero-length edge, not a self-intersection.
  Contour c{{{0, 0}, {0.01, 0}, {0.01, 0}, {0.01, 0.01}, {0, 0.01}}, {}};
  EXPECT_NO_THROW(validateContour(c));
  EXPECT_FALSE(isSelfIntersecting(c.points));
  c.points[3] = {0.0, -0.005};  // now the polygon folds through its first edge
  EXPECT_TRUE(isSelfIntersecting(c.points));
}

TEST(Contour, OrientationIsNormalised) {
  Contour c = square();
  std::reverse(c.points.begin(), c.points.end());
  c.normals = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  EXPECT_LT(signedArea(c.points), 0);
  const Contour ccw = counterClockwise(c);
  EXPECT_GT(signedArea(ccw.points), 0);
  EXPECT_EQ(ccw.normals.front().x(), 4);  // normals follow their vertices
}

}  // namespace
}  // namespace sonoservo
