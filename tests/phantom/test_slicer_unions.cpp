// Unions: boundary ownership, disjoint sections, and the non-star-shaped fallback path.
#include <gtest/gtest.h>

#include <numbers>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom {
namespace {

using testing::poseOf;
using testing::signedAreaOf;
using testing::worldPoint;

TEST(SlicerUnion, NormalSwitchesShapeWhereTheBoundaryDoes) {
  // Two overlapping spheres whose centres lie in the image plane (probe = world).
  const Eigen::Vector3d left(-0.01, 0.0, 0.0), right(0.012, 0.003, 0.0);
  const double left_radius = 0.015, right_radius = 0.012;
  Phantom phantom;
  phantom.add(makeSphere(left_radius, poseOf(left.x(), left.y(), left.z(), 0, 0, 0)));
  phantom.add(makeSphere(right_radius, poseOf(right.x(), right.y(), right.z(), 0, 0, 0)));
  const auto contours = slice(phantom, Pose::identity(), {.points = 400});
  ASSERT_EQ(contours.size(), 1u);
  const Contour& contour = contours[0];
  ASSERT_EQ(contour.size(), 400u);
  EXPECT_GT(signedAreaOf(contour.points), 0.0);
  std::vector<int> owner_of_vertex;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const Eigen::Vector3d p(contour.points[i].x(), contour.points[i].y(), 0.0);
    const double distance_left = (p - left).norm() - left_radius, distance_right = (p - right).norm() - right_radius;
    // On one circle, outside (or on) the other.
    const bool on_left = std::abs(distance_left) < 1e-15 && distance_right >= -1e-15;
    const bool on_right = std::abs(distance_right) < 1e-15 && distance_left >= -1e-15;
    ASSERT_TRUE(on_left || on_right) << "vertex " << i;
    // A corner (on both circles) comes twice: each copy carries its own side's normal, which the
    // sphere of the normal tells (the vertex is then on both spheres).
    const Eigen::Vector3d left_normal = (p - left).normalized(), right_normal = (p - right).normalized();
    const bool left_owned = on_left && (contour.normals[i] - left_normal).norm() < 1e-12;
    const bool right_owned = on_right && (contour.normals[i] - right_normal).norm() < 1e-12;
    ASSERT_TRUE(left_owned != right_owned) << "vertex " << i;
    owner_of_vertex.push_back(left_owned ? 0 : 1);
  }
  int switches = 0;
  for (std::size_t i = 0; i < owner_of_vertex.size(); ++i) {
    switches += owner_of_vertex[i] != owner_of_vertex[(i + 1) % owner_of_vertex.size()];
  }
  EXPECT_EQ(switches, 2);  // once at each of the two circle intersection points
  // Exact lens-union area: A1 + A2 - lens, versus the inscribed polygon.
  const double d = (right - left).norm();
  auto segment = [&](double r, double r_other) {
    const double half_angle = std::acos((d * d + r * r - r_other * r_other) / (2 * d * r));
    return r * r * (half_angle - 0.5 * std::sin(2 * half_angle));
  };
  const double union_area = std::numbers::pi * (left_radius * left_radius + right_radius * right_radius) -
                            segment(left_radius, right_radius) - segment(right_radius, left_radius);
  EXPECT_NEAR(signedAreaOf(contour.points) / union_area, 1.0, 5e-4);
}

TEST(SlicerUnion, DisjointSectionsComeOrderedByDecreasingArea) {
  Phantom phantom;
  phantom.add(makeSphere(0.008, poseOf(0.03, 0.0, 0.001, 0, 0, 0)));
  phantom.add(makeSphere(0.015, poseOf(-0.02, 0.01, -0.002, 0, 0, 0)));
  phantom.add(makeSphere(0.01, poseOf(0.0, 0.0, 0.05, 0, 0, 0)));  // misses the plane
  const auto contours = slice(phantom, Pose::identity(), {.points = 50});
  ASSERT_EQ(contours.size(), 2u);
  const double big_radius = std::sqrt(0.015 * 0.015 - 0.002 * 0.002);
  const double small_radius = std::sqrt(0.008 * 0.008 - 0.001 * 0.001);
  const double inscribed = 25.0 * std::sin(2 * std::numbers::pi / 50);  // area of a regular 50-gon / r^2
  EXPECT_NEAR(signedAreaOf(contours[0].points), inscribed * big_radius * big_radius, 1e-16);
  EXPECT_NEAR(signedAreaOf(contours[1].points), inscribed * small_radius * small_radius, 1e-16);
  EXPECT_LT((contours[0].points[0] - Eigen::Vector2d(-0.02 + big_radius, 0.01)).norm(), 1e-14);
  EXPECT_LT((contours[1].points[0] - Eigen::Vector2d(0.03 + small_radius, 0.0)).norm(), 1e-14);
}

/// A "U" of three capped cylinders lying in the image plane: its centroid is outside it, so no
/// centre sees it as star-shaped and the grid fallback must be used.
Phantom uShape() {
  Phantom phantom;
  phantom.add(makeCylinder(0.005, 0.03, poseOf(0, 0, 0, 0, std::numbers::pi / 2, 0)));            // bar along X
  phantom.add(makeCylinder(0.005, 0.025, poseOf(-0.025, 0.025, 0, std::numbers::pi / 2, 0, 0)));  // arms along Y
  phantom.add(makeCylinder(0.005, 0.025, poseOf(0.025, 0.025, 0, std::numbers::pi / 2, 0, 0)));
  return phantom;
}

TEST(SlicerUnion, NonStarShapedSectionUsesTheArcLengthFallback) {
  const Phantom phantom = uShape();
  const auto contours = slice(phantom, Pose::identity(), {.points = 400});
  ASSERT_EQ(contours.size(), 1u);
  const Contour& contour = contours[0];
  ASSERT_EQ(contour.size(), 400u);
  // Union of three rectangles: 6e-4 + 2 (5e-4 - 5e-5) m^2, exact: every edge is straight and the
  // 8 corners (4 outer rims, 4 inner corners where arm meets bar) are in the contour.
  // (more pairs where an arm's side is flush with the bar's cap and the owner flips at rounding)
  EXPECT_GE(testing::cornerPairStarts(contour.points).size(), 8u);
  EXPECT_NEAR(signedAreaOf(contour.points) / 1.5e-3, 1.0, 1e-12);
  double longest_edge = 0.0, shortest_edge = 1.0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const Eigen::Vector3d world = worldPoint(Pose::identity(), contour.points[i]);
    EXPECT_LT(std::abs(phantom.value(world)), 1e-9) << "vertex " << i;
    if (const auto expected = testing::expectedVertexNormal(phantom, Pose::identity(), contour.points, i)) {
      EXPECT_LT((contour.normals[i] - *expected).norm(), 1e-12) << "vertex " << i;
    }
    EXPECT_NEAR(contour.normals[i].z(), 0.0, 1e-12);  // every shape's surface is vertical here
    const double edge = (contour.points[(i + 1) % contour.size()] - contour.points[i]).norm();
    longest_edge = std::max(longest_edge, edge);
    // Arc-length spacing away from corners; next to one, the replaced samples lengthen or
    // shorten the edges (down to zero between a corner's copies).
    const bool by_a_corner =
        testing::isCornerCopy(contour.points, i) || testing::isCornerCopy(contour.points, (i + 1) % contour.size());
    if (!by_a_corner) shortest_edge = std::min(shortest_edge, edge);
  }
  // Perimeter 0.32 m over 400 vertices: about 0.8 mm apart, roughly uniform by arc length.
  EXPECT_NO_THROW(validateContour(contour));  // in particular, not self-intersecting
  EXPECT_LT(longest_edge, 3.5 * 0.32 / 400);  // corners close together take the samples beyond
  EXPECT_GT(shortest_edge, 0.3 * 0.32 / 400);
}

}  // namespace
}  // namespace sonoservo::phantom
