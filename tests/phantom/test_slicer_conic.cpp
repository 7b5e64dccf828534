// Sections of single quadrics against the closed-form conic of METHOD 7.1 / 8.1 / 8.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/conic_section.hpp"
#include "sonoservo/phantom/primitives.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom {
namespace {

using testing::poseOf;
using testing::randomProbePose;
using testing::signedAreaOf;
using testing::worldPoint;

/// Arc-length position error allowed, as a fraction of the vertex spacing (the slicer inverts a
/// chord table of 8 L rays by linear interpolation).
constexpr double kArcLengthTolerance = 1e-2;

Phantom singleShape(std::unique_ptr<Shape> shape) {
  Phantom phantom;
  phantom.add(std::move(shape));
  return phantom;
}

/// Arc length along the conic from polar angle 0 (about its centre) to each angle of a table,
/// by a dense chord sum of the closed form (independent of the slicer's own table).
class ConicArcLength {
 public:
  explicit ConicArcLength(const ConicSection& conic, int segments = 50000) : conic_(conic), length_(segments + 1, 0.0) {
    for (int k = 0; k < segments; ++k) {
      length_[k + 1] = length_[k] + (conic.pointAt(angleOf(k + 1)) - conic.pointAt(angleOf(k))).norm();
    }
  }
  double perimeter() const { return length_.back(); }
  /// Arc length from angle 0 to the point p of the conic (counter-clockwise, in [0, perimeter)).
  double at(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - conic_.centre;
    double theta = std::atan2(d.y(), d.x());
    if (theta < 0.0) theta += 2.0 * std::numbers::pi;
    const double index = theta / step();
    const auto k = std::min(static_cast<std::size_t>(index), length_.size() - 2);
    return length_[k] + (index - static_cast<double>(k)) * (length_[k + 1] - length_[k]);
  }

 private:
  double step() const { return 2.0 * std::numbers::pi / static_cast<double>(length_.size() - 1); }
  double angleOf(int k) const { return step() * k; }
  const ConicSection& conic_;
  std::vector<double> length_;
};

/// Vertices on the conic, at uniform arc length from vertex 0 (counter-clockwise): vertex i is
/// i / L of the perimeter on, to within `spacing_tolerance` of the vertex spacing.
void expectUniformArcLengthOnConic(const Contour& contour, const ConicSection& conic, double spacing_tolerance) {
  const int points = static_cast<int>(contour.size());
  const ConicArcLength arc(conic);
  const double spacing = arc.perimeter() / points;
  const double start = arc.at(contour.points[0]);
  for (int i = 0; i < points; ++i) {
    const Eigen::Vector2d d = contour.points[i] - conic.centre;
    ASSERT_NEAR(d.dot(conic.Q2 * d) / conic.kappa, 1.0, 1e-11) << "vertex " << i;
    ASSERT_LT((contour.normals[i] - conic.unitNormalAt(contour.points[i])).norm(), 1e-12) << "vertex " << i;
    const double along = std::remainder(arc.at(contour.points[i]) - start - i * spacing, arc.perimeter());
    ASSERT_LT(std::abs(along), spacing_tolerance * spacing) << "vertex " << i;
  }
}

/// Vertex 0 is where the +X ray from `centre` crosses the contour.
void expectFirstVertexOnPlusXRay(const Contour& contour, const Eigen::Vector2d& centre) {
  const Eigen::Vector2d d = contour.points[0] - centre;
  EXPECT_GT(d.x(), 0.0);
  EXPECT_LT(std::abs(d.y()), 1e-14);
}

TEST(SlicerConic, EllipsoidSectionsMatchClosedFormForRandomPoses) {
  const Pose ellipsoid_pose = poseOf(0.003, -0.002, 0.001, 0.3, 0.5, -0.2);
  const Phantom phantom = singleShape(makeEllipsoid({0.01, 0.025, 0.04}, ellipsoid_pose));
  const Shape& ellipsoid = *phantom.shapes()[0];
  std::mt19937 rng(2024);
  int sliced = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Pose probe = randomProbePose(rng, 0.008);
    const ConicSection conic = conicSection(ellipsoid, probe);
    if (!conic.exists()) continue;
    ++sliced;
    const auto contours = slice(phantom, probe, {.points = 400});
    ASSERT_EQ(contours.size(), 1u);
    const Contour& contour = contours[0];
    ASSERT_EQ(contour.size(), 400u);
    ASSERT_EQ(contour.normals.size(), 400u);
    // Recentred on the centroid: for even L the sampled ellipse is centrally symmetric, so its
    // polygon centroid is the conic's centre; P_0 on the +X ray from it, then uniform arc length.
    expectFirstVertexOnPlusXRay(contour, conic.centre);
    expectUniformArcLengthOnConic(contour, conic, kArcLengthTolerance);
    const double area = signedAreaOf(contour.points);
    EXPECT_GT(area, 0.0);                         // counter-clockwise
    EXPECT_NEAR(area / conic.area(), 1.0, 1e-3);  // inscribed polygon, O(1/L^2) (METHOD 2.3, 13.2)
    for (const auto& p : contour.points) EXPECT_LT(std::abs(ellipsoid.value(worldPoint(probe, p))), 1e-12);
    for (const auto& n : contour.normals) EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_NO_THROW(validateContour(contour));  // usable by the core's moments and interaction rows
  }
  EXPECT_GT(sliced, 20);
}

TEST(SlicerConic, PolarCentreFixesTheSampling) {
  const Phantom phantom = singleShape(makeEllipsoid({0.01, 0.025, 0.04}, poseOf(0, 0, 0, 0.4, -0.3, 0.2)));
  const Pose probe = poseOf(0.001, 0.002, 0.004, 0.1, 0.2, 0.3);
  const ConicSection conic = conicSection(*phantom.shapes()[0], probe);
  ASSERT_TRUE(conic.exists());
  const Eigen::Vector2d centre = conic.centre + Eigen::Vector2d(0.002, -0.001);  // inside, off-centre
  const auto contours = slice(phantom, probe, {.points = 101, .polar_centre = centre});
  ASSERT_EQ(contours.size(), 1u);
  // P_0 on the +X ray from the given centre, then uniform arc length counter-clockwise.
  expectFirstVertexOnPlusXRay(contours[0], centre);
  expectUniformArcLengthOnConic(contours[0], conic, kArcLengthTolerance);
  // The sampling is anchored on that centre, not the centroid: a different centre moves P_0.
  const auto about_centroid = slice(phantom, probe, {.points = 101, .polar_centre = conic.centre});
  EXPECT_GT((about_centroid[0].points[0] - contours[0].points[0]).norm(), 1e-4);
}

TEST(SlicerConic, SphereSectionIsTheCircleOfMethod81) {
  const double radius = 0.02;
  const Eigen::Vector3d centre_world(0.004, -0.003, 0.002);
  const Phantom phantom =
      singleShape(makeSphere(radius, poseOf(centre_world.x(), centre_world.y(), centre_world.z(), 0, 0, 0)));
  const Pose probe = poseOf(0.001, 0.002, -0.003, 0.7, -0.4, 0.9);
  const Eigen::Vector3d t = probe.inverseTransform(centre_world);  // sphere centre in {Rs}
  const double circle_radius = std::sqrt(radius * radius - t.z() * t.z());
  const auto contours = slice(phantom, probe, {.points = 64});
  ASSERT_EQ(contours.size(), 1u);
  for (int i = 0; i < 64; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / 64;
    const Eigen::Vector2d expected = t.head<2>() + circle_radius * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    EXPECT_LT((contours[0].points[i] - expected).norm(), 1e-13);
    // Normal ∝ (x - tx, y - ty, -tz) (METHOD 3.40).
    const Eigen::Vector3d expected_normal =
        Eigen::Vector3d(expected.x() - t.x(), expected.y() - t.y(), -t.z()).normalized();
    EXPECT_LT((contours[0].normals[i] - expected_normal).norm(), 1e-12);
  }
  // Inscribed regular 64-gon: area (L/2) r^2 sin(2π/L).
  EXPECT_NEAR(signedAreaOf(contours[0].points),
              32.0 * circle_radius * circle_radius * std::sin(2 * std::numbers::pi / 64), 1e-17);
}

TEST(SlicerConic, CylinderSideSectionIsTheEllipseOfMethod82) {
  const double radius = 0.01;
  const Pose cylinder_pose = poseOf(0.002, 0.001, 0.0, 0.35, -0.2, 0.1);
  const Phantom phantom = singleShape(makeCylinder(radius, 0.05, cylinder_pose));
  const Pose probe = poseOf(0.0, 0.0, 0.001, 0.0, 0.0, 0.4);
  const Eigen::Matrix3d infinite_cylinder =
      Eigen::Vector3d(1 / (radius * radius), 1 / (radius * radius), 0).asDiagonal();
  const ConicSection conic = conicSection(infinite_cylinder, cylinder_pose, probe);
  const auto contours = slice(phantom, probe, {.points = 400});
  ASSERT_EQ(contours.size(), 1u);
  expectFirstVertexOnPlusXRay(contours[0], conic.centre);
  expectUniformArcLengthOnConic(contours[0], conic, kArcLengthTolerance);
  // a = π a1 a2 / |uz| with u the axis in {Rs} (METHOD 8.2).
  const Eigen::Vector3d axis = probe.rotation.transpose() * cylinder_pose.rotation * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(conic.area(), std::numbers::pi * radius * radius / std::abs(axis.z()), 1e-18);
  EXPECT_NEAR(signedAreaOf(contours[0].points) / conic.area(), 1.0, 2e-4);
  for (const auto& n : contours[0].normals) EXPECT_NEAR(n.dot(axis), 0.0, 1e-14);  // side normals ⟂ axis
}

TEST(SlicerConic, PlaneThroughACapHasAxialNormalsOnTheCapPart) {
  const double radius = 0.01, half_length = 0.01;
  const Phantom phantom = singleShape(makeCylinder(radius, half_length, Pose::identity()));
  // A plane tilted 1 rad about X through the point (0, 0, 0.008): it leaves through the top cap.
  const Pose probe = poseOf(0.0, 0.0, 0.008, 1.0, 0.0, 0.0);
  const auto contours = slice(phantom, probe, {.points = 400});
  ASSERT_EQ(contours.size(), 1u);
  const Eigen::Vector3d axis_in_probe = probe.rotation.transpose() * Eigen::Vector3d::UnitZ();
  int cap_vertices = 0, side_vertices = 0;
  for (std::size_t i = 0; i < contours[0].size(); ++i) {
    const Eigen::Vector3d local = worldPoint(probe, contours[0].points[i]);  // cylinder frame = world
    const Eigen::Vector3d& n = contours[0].normals[i];
    if (testing::isCornerCopy(contours[0].points, i)) continue;  // on the rim: see test_slicer_corners
    if (std::abs(local.z() - half_length) < 1e-14) {
      ++cap_vertices;
      EXPECT_LT((n - axis_in_probe).norm(), 1e-14);  // +axis on the top cap
      EXPECT_LE(local.head<2>().norm(), radius * (1 + 1e-12));
    } else {
      ++side_vertices;
      EXPECT_NEAR(local.head<2>().norm(), radius, 1e-14);
      EXPECT_NEAR(n.dot(axis_in_probe), 0.0, 1e-14);
      EXPECT_LE(local.z(), half_length);
    }
  }
  EXPECT_GT(cap_vertices, 40);
  EXPECT_GT(side_vertices, 40);
  EXPECT_GT(signedAreaOf(contours[0].points), 0.0);
}

TEST(SlicerConic, CylinderAlongThePlaneGivesARectangle) {
  // Axis along the probe's X, 3 mm off the plane: the section is |x| <= H, |y| <= sqrt(R^2 - d^2).
  const double radius = 0.01, half_length = 0.02, offset = 0.003;
  const Phantom phantom =
      singleShape(makeCylinder(radius, half_length, poseOf(0, 0, offset, 0, std::numbers::pi / 2, 0)));
  const double half_width = std::sqrt(radius * radius - offset * offset);
  const auto contours = slice(phantom, Pose::identity(), {.points = 400});
  ASSERT_EQ(contours.size(), 1u);
  int on_caps = 0, on_side = 0;
  for (std::size_t i = 0; i < contours[0].size(); ++i) {
    const Eigen::Vector2d& p = contours[0].points[i];
    const Eigen::Vector3d& n = contours[0].normals[i];
    if (testing::isCornerCopy(contours[0].points, i)) continue;  // the rectangle's corners: see test_slicer_corners
    if (std::abs(std::abs(p.x()) - half_length) < 1e-15) {
      ++on_caps;
      EXPECT_LE(std::abs(p.y()), half_width);
      EXPECT_LT((n - Eigen::Vector3d(p.x() > 0 ? 1 : -1, 0, 0)).norm(), 1e-12);  // the cap normal is ±axis
    } else {
      ++on_side;
      EXPECT_NEAR(std::abs(p.y()), half_width, 1e-15);
      // Radial normal ∝ (0, y, -offset): points away from the axis.
      EXPECT_LT((n - Eigen::Vector3d(0, p.y(), -offset).normalized()).norm(), 1e-12);
    }
  }
  EXPECT_GT(on_caps, 20);
  EXPECT_GT(on_side, 200);
  // The four corners are exact, so the polygon is the 4 H w rectangle itself.
  EXPECT_NEAR(signedAreaOf(contours[0].points) / (4.0 * half_length * half_width), 1.0, 1e-14);
}

TEST(SlicerConic, ConicSectionRejectsDegenerateInput) {
  const Eigen::Matrix3d infinite_cylinder = Eigen::Vector3d(1e4, 1e4, 0).asDiagonal();
  // Axis along the probe's X: parallel to the image plane, Q2 is singular.
  EXPECT_THROW(conicSection(infinite_cylinder, poseOf(0, 0, 0, 0, std::numbers::pi / 2, 0), Pose::identity()),
               std::invalid_argument);
  const auto cylinder = makeCylinder(0.01, 0.02, Pose::identity());
  EXPECT_THROW(conicSection(*cylinder, Pose::identity()), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::phantom
