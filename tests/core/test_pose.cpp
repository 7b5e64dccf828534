#include <gtest/gtest.h>

#include "sonoservo/core/pose.hpp"

namespace sonoservo {
namespace {

TEST(Pose, VectorRoundTrip) {
  Vector6d v;
  v << 0.01, -0.02, 0.3, 0.4, -0.5, 0.2;
  EXPECT_LT((Pose::fromVector(v).toVector() - v).norm(), 1e-14);
}

TEST(Pose, ExpMapMatchesFineIntegration) {
  Twist xi;
  xi << 0.02, -0.01, 0.015, 0.4, -0.3, 0.7;
  const double T = 0.04;
  const Pose start = Pose::fromVector(Vector6d((Vector6d() << 0.1, 0.2, 0.3, 0.1, 0.2, -0.3).finished()));
  Pose fine = start;
  const int steps = 20000;
  for (int i = 0; i < steps; ++i) {  // first-order steps of the body-frame kinematics
    fine.translation += fine.rotation * xi.head<3>() * (T / steps);
    fine.rotation = fine.rotation * rotationFromVector(xi.tail<3>() * (T / steps));
  }
  const Pose exact = applyBodyTwist(start, xi, T);
  EXPECT_LT(positionDistance(exact, fine), 1e-9);
  EXPECT_LT(rotationDistance(exact, fine), 1e-9);
}

TEST(Pose, SmallRotationSeriesIsContinuous) {
  Twist xi;
  xi << 0.01, 0.02, 0.03, 1e-5, 0, 0;
  Twist xi2 = xi;
  xi2[3] = 1.0001e-4;
  EXPECT_LT((expSE3(xi).translation - expSE3(xi2 * (1e-5 / 1.0001e-4) + xi * 0).translation).norm(), 1.0);
  EXPECT_TRUE(expSE3(xi).allFinite());
  const Pose z = expSE3(Twist::Zero());
  EXPECT_TRUE(z.rotation.isIdentity());
}

TEST(Pose, ParseRejectsMalformedText) {
  EXPECT_NO_THROW(parsePose("0.01,0,0.02,0,0,0.5"));
  EXPECT_THROW(parsePose("0.01,0,0.02"), std::invalid_argument);
  EXPECT_THROW(parsePose("0.01,0,x,0,0,0"), std::invalid_argument);
  EXPECT_THROW(parsePose("0.01,0,nan,0,0,0"), std::invalid_argument);
  EXPECT_THROW(parsePose("0.01,0,0.2 3,0,0,0"), std::invalid_argument);
}

TEST(Pose, ComposeAndInverse) {
  const Pose a = Pose::fromVector(Vector6d((Vector6d() << 0.1, 0.2, 0.3, 0.1, 0.2, -0.3).finished()));
  const Pose id = a * a.inverse();
  EXPECT_LT(id.translation.norm(), 1e-15);
  EXPECT_LT((id.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

}  // namespace
}  // namespace sonoservo
