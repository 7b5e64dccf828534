// Primitive shapes: F sign, analytic gradients against central finite differences, bounding balls.
#include <gtest/gtest.h>

#include <random>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/phantom.hpp"
#include "sonoservo/phantom/primitives.hpp"

namespace sonoservo::phantom {
namespace {

using testing::poseOf;

std::vector<std::unique_ptr<Shape>> sampleShapes() {
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(makeSphere(0.02, poseOf(0.01, -0.02, 0.03, 0.3, -0.2, 0.5)));
  shapes.push_back(makeEllipsoid({0.01, 0.025, 0.04}, poseOf(-0.01, 0.0, 0.02, 0.4, 0.1, -0.7)));
  shapes.push_back(makeCylinder(0.01, 0.03, poseOf(0.0, 0.01, -0.01, -0.5, 0.6, 0.2)));
  return shapes;
}

Eigen::Vector3d finiteDifferenceGradient(const Shape& shape, const Eigen::Vector3d& p, double h) {
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
    g[k] = (shape.value(p + e) - shape.value(p - e)) / (2.0 * h);
  }
  return g;
}

TEST(Shapes, GradientsMatchFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& shape : sampleShapes()) {
    int checked = 0;
    while (checked < 200) {
      const Eigen::Vector3d p =
          shape->pose().translation + shape->boundingRadius() * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      if (shape->kind() == "cylinder") {
        // Stay away from the kink where the side and cap terms tie: there F is not differentiable.
        const Eigen::Vector3d local = shape->pose().inverseTransform(p);
        const auto& cylinder = static_cast<const Cylinder&>(*shape);
        const double side = local.head<2>().squaredNorm() / std::pow(cylinder.radius(), 2) - 1.0;
        const double cap = std::pow(local.z() / cylinder.halfLength(), 2) - 1.0;
        if (std::abs(side - cap) < 1e-2) continue;
      }
      const Eigen::Vector3d analytic = shape->gradient(p);
      const Eigen::Vector3d numeric = finiteDifferenceGradient(*shape, p, 1e-7);
      EXPECT_LT((analytic - numeric).norm(), 1e-6 * analytic.norm()) << shape->kind();
      ++checked;
    }
  }
}

TEST(Shapes, SignAndBoundingBall) {
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  for (const auto& shape : sampleShapes()) {
    EXPECT_LT(shape->value(shape->pose().translation), 0.0) << shape->kind();
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d direction = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      const Eigen::Vector3d outside = shape->pose().translation + 1.0001 * shape->boundingRadius() * direction;
      EXPECT_GT(shape->value(outside), 0.0) << shape->kind();
    }
  }
}

TEST(Shapes, EllipsoidSurfacePointsHaveZeroValue) {
  const Eigen::Vector3d axes(0.01, 0.025, 0.04);
  const Pose pose = poseOf(0.01, 0.02, -0.03, 0.2, 0.3, 0.4);
  const auto ellipsoid = makeEllipsoid(axes, pose);
  for (double u = 0.1; u < 3.1; u += 0.5) {
    for (double v = 0.0; v < 6.2; v += 0.7) {
      const Eigen::Vector3d local(axes.x() * std::sin(u) * std::cos(v), axes.y() * std::sin(u) * std::sin(v),
                                  axes.z() * std::cos(u));
      EXPECT_NEAR(ellipsoid->value(pose.transform(local)), 0.0, 1e-14);
    }
  }
}

TEST(Shapes, CylinderCapsAndSideAreExact) {
  const auto cylinder = makeCylinder(0.01, 0.03, Pose::identity());
  EXPECT_NEAR(cylinder->value({0.006, 0.008, 0.01}), 0.0, 1e-15);   // on the side
  EXPECT_NEAR(cylinder->value({0.003, -0.004, 0.03}), 0.0, 1e-15);  // on the top cap
  EXPECT_LT(cylinder->value({0.0099, 0.0, 0.0299}), 0.0);
  EXPECT_GT(cylinder->value({0.0, 0.0, 0.0301}), 0.0);
  EXPECT_GT(cylinder->value({0.0101, 0.0, 0.0}), 0.0);
  const Eigen::Vector3d cap_normal = cylinder->gradient({0.003, -0.004, -0.03}).normalized();
  EXPECT_LT((cap_normal - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  const Eigen::Vector3d side_normal = cylinder->gradient({0.006, 0.008, 0.01}).normalized();
  EXPECT_LT((side_normal - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 1e-15);
}

TEST(Shapes, UnionOwnerIsTheShapeWithSmallestValue) {
  Phantom phantom;
  phantom.add(makeSphere(0.02, poseOf(-0.015, 0, 0, 0, 0, 0)));
  phantom.add(makeSphere(0.01, poseOf(0.015, 0, 0, 0, 0, 0)));
  EXPECT_EQ(phantom.owner({-0.02, 0.0, 0.0}), 0u);
  EXPECT_EQ(phantom.owner({0.02, 0.0, 0.0}), 1u);
  // At the right sphere's far pole, F of the union is zero and the normal is that sphere's.
  EXPECT_NEAR(phantom.value({0.025, 0.0, 0.0}), 0.0, 1e-15);
  EXPECT_LT((phantom.gradient({0.025, 0.0, 0.0}).normalized() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  // The bounding ball encloses both spheres.
  const Eigen::Vector3d centre = phantom.boundingCentre();
  EXPECT_GE(phantom.boundingRadius(), (Eigen::Vector3d(-0.035, 0, 0) - centre).norm() - 1e-15);
  EXPECT_GE(phantom.boundingRadius(), (Eigen::Vector3d(0.025, 0, 0) - centre).norm() - 1e-15);
}

TEST(Shapes, RejectBadSizesAndPoses) {
  EXPECT_THROW(makeSphere(0.0, Pose::identity()), InvalidPhantom);
  EXPECT_THROW(makeSphere(std::nan(""), Pose::identity()), InvalidPhantom);
  EXPECT_THROW(makeEllipsoid({0.01, -0.02, 0.03}, Pose::identity()), InvalidPhantom);
  EXPECT_THROW(makeCylinder(0.01, 0.0, Pose::identity()), InvalidPhantom);
  Pose sheared;
  sheared.rotation(0, 1) = 0.5;
  EXPECT_THROW(makeSphere(0.01, sheared), InvalidPhantom);
  Phantom empty;
  EXPECT_THROW(empty.value(Eigen::Vector3d::Zero()), InvalidPhantom);
  EXPECT_THROW(empty.add(nullptr), InvalidPhantom);
  Phantom one;
  one.add(makeSphere(0.01, Pose::identity()));
  EXPECT_THROW(one.value(Eigen::Vector3d(std::nan(""), 0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::phantom
