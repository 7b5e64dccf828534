// Corners of sections: where the boundary passes from one surface to another (two shapes of a
// union, a cylinder's side and cap) the contour holds the exact corner twice, once with each
// side's normal, in place of the two nearest samples. Checked against closed forms, and by the
// smoothness of the polygon moments under in-plane translation (which corner cutting spoils).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom {
namespace {

using testing::cornerPairStarts;
using testing::isCornerCopy;
using testing::pieceNormalInProbe;
using testing::poseOf;
using testing::signedAreaOf;
using testing::SurfacePiece;
using testing::surfacePieceAt;
using testing::worldPoint;

/// A cylinder (R = H = 1 cm) cut by a plane tilted 1 rad about X through (0, 0, 8 mm): it leaves
/// through the top cap along a chord, so the section has two rim corners.
Phantom shortCylinder() {
  Phantom phantom;
  phantom.add(makeCylinder(0.01, 0.01, Pose::identity()));
  return phantom;
}
const Pose kThroughTopCap = poseOf(0.0, 0.0, 0.008, 1.0, 0.0, 0.0);

/// Two overlapping spheres with centres near the plane z = 0 (probe = world).
Phantom twoSpheres() {
  Phantom phantom;
  phantom.add(makeSphere(0.015, poseOf(-0.01, 0.0, 0.001, 0, 0, 0)));
  phantom.add(makeSphere(0.012, poseOf(0.012, 0.003, -0.002, 0, 0, 0)));
  return phantom;
}

double pieceValue(const Phantom& phantom, const SurfacePiece& piece, const Eigen::Vector3d& world) {
  const Shape& shape = *phantom.shapes()[piece.shape];
  return shape.localPieceValue(piece.piece, shape.pose().inverseTransform(world));
}

/// Checks every corner pair (i, i + 1) whose neighbours i - 1 and i + 2 are ordinary vertices:
/// the point lies on both surfaces and on the phantom's boundary, the first copy carries the normal
/// of the surface the boundary comes from (the owner at vertex i - 1), the second the normal of the
/// surface it goes on along (the owner at vertex i + 2). Returns the pair starts.
std::vector<std::size_t> expectExactCorners(const Phantom& phantom, const Pose& probe, const Contour& contour) {
  const auto& points = contour.points;
  const std::size_t n = points.size();
  const std::vector<std::size_t> starts = cornerPairStarts(points);
  for (const std::size_t i : starts) {
    const std::size_t before = (i + n - 1) % n, second = (i + 1) % n, after = (i + 2) % n;
    EXPECT_FALSE(isCornerCopy(points, before) || isCornerCopy(points, after)) << "adjacent corners at " << i;
    const Eigen::Vector3d corner = worldPoint(probe, points[i]);
    const SurfacePiece from = surfacePieceAt(phantom, worldPoint(probe, points[before]));
    const SurfacePiece to = surfacePieceAt(phantom, worldPoint(probe, points[after]));
    EXPECT_NE(from, to) << "corner " << i << " between samples of one surface";
    EXPECT_LT(std::abs(pieceValue(phantom, from, corner)), 1e-12) << "corner " << i;
    EXPECT_LT(std::abs(pieceValue(phantom, to, corner)), 1e-12) << "corner " << i;
    EXPECT_LT(std::abs(phantom.value(corner)), 1e-12) << "corner " << i;
    EXPECT_LT((contour.normals[i] - pieceNormalInProbe(phantom, probe, from, corner)).norm(), 1e-12) << i;
    EXPECT_LT((contour.normals[second] - pieceNormalInProbe(phantom, probe, to, corner)).norm(), 1e-12) << i;
  }
  return starts;
}

/// Arc-length sampling about a known centre: vertex 0 on the +X ray from it, every vertex
/// counter-clockwise of the previous one about it (no fold); the vertices within `window` + 1 of a
/// corner pair slide along the contour towards it, and every other edge is one vertex spacing
/// (perimeter / L, to `spacing_tolerance` relative).
void expectArcLengthSamplesAndCornersInPlace(const Contour& contour, const Eigen::Vector2d& centre, int window,
                                             double spacing_tolerance) {
  const std::size_t n = contour.size();
  auto angle_of = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - centre;
    return std::atan2(d.y(), d.x());
  };
  std::vector<bool> near_corner(n, false);
  for (const std::size_t i : cornerPairStarts(contour.points)) {
    for (int j = -window - 1; j <= window + 2; ++j) near_corner[(i + n + j) % n] = true;
  }
  double perimeter = 0.0;
  for (std::size_t j = 0; j < n; ++j) perimeter += (contour.points[(j + 1) % n] - contour.points[j]).norm();
  const double spacing = perimeter / static_cast<double>(n);
  if (!near_corner[0]) {
    EXPECT_LT(std::abs(angle_of(contour.points[0])), 1e-12);
    EXPECT_GT(contour.points[0].x(), centre.x());
  }
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector2d& p = contour.points[j];
    const Eigen::Vector2d& q = contour.points[(j + 1) % n];
    const double step = std::remainder(angle_of(q) - angle_of(p), 2 * std::numbers::pi);
    EXPECT_GE(step, 0.0) << "vertex " << j;  // counter-clockwise about the centre, never back
    if (!near_corner[j] && !near_corner[(j + 1) % n]) {
      EXPECT_NEAR((q - p).norm() / spacing, 1.0, spacing_tolerance) << "edge " << j;
    }
  }
}

TEST(SlicerCorners, CylinderThroughACapHasBothRimCornersExactly) {
  const Phantom phantom = shortCylinder();
  for (const int points : {1000, 401, 64}) {
    const auto contours = slice(phantom, kThroughTopCap, {.points = points});
    ASSERT_EQ(contours.size(), 1u);
    const Contour& contour = contours[0];
    EXPECT_EQ(contour.size(), static_cast<std::size_t>(points));
    EXPECT_GT(signedAreaOf(contour.points), 0.0);  // counter-clockwise
    EXPECT_NO_THROW(validateContour(contour));
    const auto corners = expectExactCorners(phantom, kThroughTopCap, contour);
    ASSERT_EQ(corners.size(), 2u) << "L = " << points;
    // Closed form: the rim corners are where the plane meets the circle r = R, z = H. In probe
    // coordinates the plane's y' axis climbs at 1 rad, so z = 0.008 + y' sin 1 = H there.
    const double y_probe = 0.002 / std::sin(1.0);
    const double x_corner = std::sqrt(0.01 * 0.01 - std::pow(y_probe * std::cos(1.0), 2));
    for (const std::size_t i : corners) {
      EXPECT_NEAR(contour.points[i].y(), y_probe, 1e-15);
      EXPECT_NEAR(std::abs(contour.points[i].x()), x_corner, 1e-15);
    }
    // Counter-clockwise, the top cap (y' = y_probe, the highest part) is run from +x to -x.
    const Contour& c = contour;
    const std::size_t enter_cap = c.points[corners[0]].x() > 0 ? corners[0] : corners[1];
    EXPECT_NEAR(c.normals[enter_cap].dot(kThroughTopCap.rotation.transpose() * Eigen::Vector3d::UnitZ()), 0.0, 1e-15);
    EXPECT_LT(
        (c.normals[(enter_cap + 1) % c.size()] - kThroughTopCap.rotation.transpose() * Eigen::Vector3d::UnitZ()).norm(),
        1e-15);
  }
}

TEST(SlicerCorners, FixedCentreKeepsTheOtherSamplesAtUniformArcLength) {
  const Eigen::Vector2d centre(0.0005, -0.001);
  const auto contour = slice(shortCylinder(), kThroughTopCap, {.points = 1000, .polar_centre = centre}).at(0);
  EXPECT_EQ(contour.size(), 1000u);
  EXPECT_EQ(cornerPairStarts(contour.points).size(), 2u);
  expectArcLengthSamplesAndCornersInPlace(contour, centre, 8, 1e-2);
  const auto union_contour = slice(twoSpheres(), Pose::identity(), {.points = 1000, .polar_centre = centre}).at(0);
  EXPECT_EQ(union_contour.size(), 1000u);
  EXPECT_EQ(expectExactCorners(twoSpheres(), Pose::identity(), union_contour).size(), 2u);
  expectArcLengthSamplesAndCornersInPlace(union_contour, centre, 8, 1e-2);
}

TEST(SlicerCorners, TwoSphereUnionCornersAreTheCircleIntersections) {
  const Phantom phantom = twoSpheres();
  const auto contours = slice(phantom, Pose::identity(), {.points = 1000});
  ASSERT_EQ(contours.size(), 1u);
  const Contour& contour = contours[0];
  EXPECT_EQ(contour.size(), 1000u);
  EXPECT_NO_THROW(validateContour(contour));
  const auto corners = expectExactCorners(phantom, Pose::identity(), contour);
  ASSERT_EQ(corners.size(), 2u);
  // Closed form: circles of radii sqrt(R^2 - z^2) about (-0.01, 0) and (0.012, 0.003).
  const Eigen::Vector2d a(-0.01, 0.0), b(0.012, 0.003);
  const double ra = std::sqrt(0.015 * 0.015 - 0.001 * 0.001), rb = std::sqrt(0.012 * 0.012 - 0.002 * 0.002);
  const double d = (b - a).norm(), along = (d * d + ra * ra - rb * rb) / (2 * d);
  const Eigen::Vector2d axis = (b - a) / d, across(-axis.y(), axis.x());
  const double half_chord = std::sqrt(ra * ra - along * along);
  for (const std::size_t i : corners) {
    const double error = std::min((contour.points[i] - (a + along * axis + half_chord * across)).norm(),
                                  (contour.points[i] - (a + along * axis - half_chord * across)).norm());
    EXPECT_LT(error, 1e-16);
  }
}

TEST(SlicerCorners, RectangularSectionIsExact) {
  // A cylinder along the probe's X, 3 mm off the plane: the section is the rectangle |x| <= H,
  // |y| <= w. All four corners are exact, so the polygon is the rectangle itself.
  const double radius = 0.01, half_length = 0.02, offset = 0.003;
  Phantom phantom;
  phantom.add(makeCylinder(radius, half_length, poseOf(0, 0, offset, 0, std::numbers::pi / 2, 0)));
  const double half_width = std::sqrt(radius * radius - offset * offset);
  const Contour contour = slice(phantom, Pose::identity(), {.points = 400}).at(0);
  EXPECT_EQ(contour.size(), 400u);
  const auto corners = expectExactCorners(phantom, Pose::identity(), contour);
  ASSERT_EQ(corners.size(), 4u);
  for (const std::size_t i : corners) {
    EXPECT_NEAR(std::abs(contour.points[i].x()), half_length, 1e-17);
    EXPECT_NEAR(std::abs(contour.points[i].y()), half_width, 1e-17);
  }
  EXPECT_NEAR(signedAreaOf(contour.points) / (4 * half_length * half_width), 1.0, 1e-14);
}

struct PolygonMoments {
  double area;
  Eigen::Vector2d centroid;
};

/// Exact area and centroid of the polygon (METHOD 2.3).
PolygonMoments polygonMoments(const std::vector<Eigen::Vector2d>& points) {
  double twice_area = 0.0;
  Eigen::Vector2d six_moment = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    const auto& q = points[(k + 1) % points.size()];
    const double c = p.x() * q.y() - q.x() * p.y();
    twice_area += c;
    six_moment += c * (p + q);
  }
  return {0.5 * twice_area, six_moment / (3.0 * twice_area)};
}

/// Central differences of (xg, yg, a / sqrt(a0)) under the in-plane translation `dof` (0: vx,
/// 1: vy) of the probe, sampling about a fixed centre. The area rate is scaled by the section's
/// size sqrt(a0) so that it reads as a relative error.
struct TranslationRates {
  Eigen::Vector2d centroid_rate;
  double scaled_area_rate;
  std::vector<std::vector<std::size_t>> corner_pairs;  ///< corner pair starts of the two slices
};
TranslationRates translationRates(const Phantom& phantom, const Pose& probe, int dof, double h,
                                  const SliceOptions& options) {
  Twist twist = Twist::Zero();
  twist[dof] = 1.0;
  const Contour plus = slice(phantom, applyBodyTwist(probe, twist, h), options).at(0);
  const Contour minus = slice(phantom, applyBodyTwist(probe, twist, -h), options).at(0);
  const PolygonMoments p = polygonMoments(plus.points), m = polygonMoments(minus.points);
  const double size = std::sqrt(0.5 * (p.area + m.area));
  return {(p.centroid - m.centroid) / (2 * h),
          (p.area - m.area) / (2 * h) / size,
          {cornerPairStarts(plus.points), cornerPairStarts(minus.points)}};
}

/// Translating the probe by v in its plane moves the section by -v: d(xg, yg)/dv = -e_dof and
/// d(a)/dv = 0, whatever the section. The polygon reproduces that up to its own O(1/L^2) error
/// (an inscribed polygon sampled on fixed rays is not exactly translation invariant: one sphere
/// alone gives |d(xg)/dvx + 1| = 6.6e-6 at L = 1000 about an off-centre point, the cylinder below
/// 3e-3 when its corners were cut). The corner pairs must stay on the same rays across the
/// stencil: when a corner crosses a ray the replaced samples change (a jump of O(h^3 curvature)).
void expectTranslationInvariance(const Phantom& phantom, const Pose& probe, int points, double tolerance) {
  const Contour at_pose = slice(phantom, probe, {.points = points}).at(0);
  ASSERT_GE(cornerPairStarts(at_pose.points).size(), 2u) << "the section should have corners";
  const SliceOptions fixed{.points = points, .polar_centre = polygonMoments(at_pose.points).centroid};
  for (const int dof : {0, 1}) {
    const TranslationRates fine = translationRates(phantom, probe, dof, 5e-7, fixed);
    const TranslationRates coarse = translationRates(phantom, probe, dof, 1e-6, fixed);
    ASSERT_EQ(fine.corner_pairs[0], coarse.corner_pairs[0]) << "a corner crossed a ray: pick another pose";
    ASSERT_EQ(fine.corner_pairs[1], coarse.corner_pairs[1]) << "a corner crossed a ray: pick another pose";
    ASSERT_EQ(fine.corner_pairs[0], fine.corner_pairs[1]) << "a corner crossed a ray: pick another pose";
    const Eigen::Vector2d expected = -Eigen::Vector2d::Unit(dof);
    EXPECT_LT((fine.centroid_rate - expected).cwiseAbs().maxCoeff(), tolerance) << "dof " << dof << " L " << points;
    EXPECT_LT(std::abs(fine.scaled_area_rate), tolerance) << "dof " << dof << " L " << points;
    // Smooth in the pose: the central difference moves by O(h^2) only when the step doubles.
    EXPECT_LT((fine.centroid_rate - coarse.centroid_rate).norm(), 3e-8) << "dof " << dof;
    EXPECT_LT(std::abs(fine.scaled_area_rate - coarse.scaled_area_rate), 3e-8) << "dof " << dof;
  }
}

TEST(SlicerCorners, CylinderThroughACapIsTranslationInvariantToSecondOrder) {
  expectTranslationInvariance(shortCylinder(), kThroughTopCap, 1000, 5e-5);
  expectTranslationInvariance(shortCylinder(), kThroughTopCap, 4000, 5e-6);
}

TEST(SlicerCorners, TwoShapeUnionIsTranslationInvariantToSecondOrder) {
  // An ellipsoid with a sphere bulging out of one side: two concave corners.
  Phantom phantom;
  phantom.add(makeEllipsoid({0.012, 0.02, 0.03}, poseOf(0, 0, 0, 0.1, 0.2, 0)));
  phantom.add(makeSphere(0.009, poseOf(0.009, 0.008, 0.002, 0, 0, 0)));
  expectTranslationInvariance(phantom, Pose::identity(), 1000, 1e-4);
  expectTranslationInvariance(phantom, Pose::identity(), 4000, 1e-5);
}

}  // namespace
}  // namespace sonoservo::phantom
