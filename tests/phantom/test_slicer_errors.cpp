// Planes that miss, and bad input to the slicer: clear exceptions, never garbage.
#include <gtest/gtest.h>

#include <cmath>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom {
namespace {

using testing::poseOf;

Phantom ellipsoidPhantom() {
  Phantom phantom;
  phantom.add(makeEllipsoid({0.01, 0.01, 0.04}, Pose::identity()));
  return phantom;
}

std::string noSectionMessage(const Phantom& phantom, const Pose& probe) {
  try {
    slice(phantom, probe);
  } catch (const NoSection& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(SlicerErrors, PlanesThatMissThrowNoSection) {
  const Phantom phantom = ellipsoidPhantom();
  // Far beyond the bounding ball.
  EXPECT_NE(noSectionMessage(phantom, poseOf(0, 0, 0.5, 0, 0, 0)).find("probe plane does not cut the phantom"),
            std::string::npos);
  // Inside the bounding ball (radius 0.04) but past the short semi-axis: x = 0.0101.
  EXPECT_NE(noSectionMessage(phantom, poseOf(0.0101, 0, 0, 0, std::numbers::pi / 2, 0))
                .find("probe plane does not cut the phantom"),
            std::string::npos);
  // Just inside: it does cut.
  EXPECT_EQ(slice(phantom, poseOf(0.0099, 0, 0, 0, std::numbers::pi / 2, 0)).size(), 1u);
  // Between two spheres.
  Phantom two;
  two.add(makeSphere(0.01, poseOf(0, 0, 0.02, 0, 0, 0)));
  two.add(makeSphere(0.01, poseOf(0, 0, -0.02, 0, 0, 0)));
  EXPECT_THROW(slice(two, Pose::identity()), NoSection);
}

TEST(SlicerErrors, BadInputIsRejectedWithAClearMessage) {
  const Phantom phantom = ellipsoidPhantom();
  EXPECT_THROW(slice(phantom, Pose::identity(), {.points = 2}), std::invalid_argument);
  EXPECT_THROW(slice(phantom, poseOf(std::nan(""), 0, 0, 0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(slice(phantom, Pose::identity(), {.points = 10, .polar_centre = Eigen::Vector2d(NAN, 0)}),
               std::invalid_argument);
  EXPECT_THROW(slice(phantom, Pose::identity(), {.points = 10, .polar_centre = Eigen::Vector2d(0.05, 0)}),
               std::invalid_argument);
  EXPECT_THROW(slice(Phantom{}, Pose::identity()), std::invalid_argument);
  Pose scaled;
  scaled.rotation *= 1.1;
  EXPECT_THROW(slice(phantom, scaled), std::invalid_argument);
  EXPECT_THROW(normalsAt(phantom, Pose::identity(), {Eigen::Vector2d(NAN, 0)}), std::invalid_argument);
  EXPECT_THROW(normalsAt(Phantom{}, Pose::identity(), {Eigen::Vector2d(0, 0)}), std::invalid_argument);
}

TEST(SlicerErrors, SectionWithAHoleIsReportedAsUnsupported) {
  // Four cylinders in the image plane forming a closed square frame.
  Phantom frame;
  const double pi = std::numbers::pi;
  frame.add(makeCylinder(0.003, 0.02, poseOf(0, -0.017, 0, 0, pi / 2, 0)));
  frame.add(makeCylinder(0.003, 0.02, poseOf(0, 0.017, 0, 0, pi / 2, 0)));
  frame.add(makeCylinder(0.003, 0.02, poseOf(-0.017, 0, 0, pi / 2, 0, 0)));
  frame.add(makeCylinder(0.003, 0.02, poseOf(0.017, 0, 0, pi / 2, 0, 0)));
  EXPECT_THROW(slice(frame, Pose::identity()), UnsupportedSection);
}

TEST(Normals, NormalsAtMatchTheOwnersGradient) {
  const Phantom phantom = ellipsoidPhantom();
  const Pose probe = poseOf(0.001, 0.002, 0.003, 0.3, 0.2, 0.1);
  const std::vector<Eigen::Vector2d> points = {{0.005, 0.0}, {0.0, -0.004}, {0.003, 0.003}};
  const auto normals = normalsAt(phantom, probe, points);
  ASSERT_EQ(normals.size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    // Ellipsoid gradient 2 M oP (METHOD 4.32), rotated into the probe frame.
    const Eigen::Vector3d object_point = probe.transform({points[k].x(), points[k].y(), 0.0});
    const Eigen::Vector3d gradient = 2.0 * object_point.cwiseQuotient(Eigen::Vector3d(1e-4, 1e-4, 16e-4));
    EXPECT_LT((normals[k] - (probe.rotation.transpose() * gradient).normalized()).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace sonoservo::phantom
