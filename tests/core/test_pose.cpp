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

// (1 - cos t)/t^2 and (t - sin t)/t^3 by their Taylor series in long double (no cancellation).
void referenceCoefficients(long double t, long double& a, long double& b) {
  a = b = 0;
  long double term_a = 0.5L, term_b = 1.0L / 6;
  for (int k = 0; k < 12; ++k) {
    a += term_a;
    b += term_b;
    term_a *= -t * t / ((2 * k + 3) * (2 * k + 4));
    term_b *= -t * t / ((2 * k + 4) * (2 * k + 5));
  }
}

TEST(Pose, ExpMapIsAccurateForSmallAndLargeRotations) {
  // expSE3 switches from series to closed-form coefficients at 1e-2 rad (METHOD 1.4).
  for (double th : {1e-7, 1e-4, 0.99e-2, 1.01e-2, 0.3, 2.0}) {
    Twist xi;
    xi << 0.01, 0.02, 0.03, th * 0.6, -th * 0.8, 0.0;
    long double a, b;
    referenceCoefficients(th, a, b);
    const Eigen::Matrix3d W = skew(xi.tail<3>());
    const Eigen::Vector3d expected =
        (Eigen::Matrix3d::Identity() + double(a) * W + double(b) * W * W) * Eigen::Vector3d(xi.head<3>());
    // Relative to |v T|: 1e-14 leaves room for the closed form just above the switch; a switch at
    // 1e-4 rad (where the closed form loses 1e-8 of a) gives 3e-13 and fails.
    EXPECT_LT((expSE3(xi).translation - expected).norm(), 1e-14 * xi.head<3>().norm()) << th;
  }
  EXPECT_TRUE(expSE3(Twist::Zero()).rotation.isIdentity());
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

// A frame {Ra} rigidly attached to a moving frame {Rb}: moving b by exp(xi_b) moves a by
// exp(Ad(a_T_b) xi_b), for a finite displacement and not only to first order.
TEST(Pose, AttachedFrameTwistConjugatesTheExponential) {
  const Pose a_T_b = Pose::fromVector(Vector6d((Vector6d() << 0.05, -0.12, 0.30, 0.4, -1.1, 0.7).finished()));
  const Twist xi_b = (Twist() << 0.2, -0.1, 0.05, 0.9, 0.3, -0.6).finished();
  const Pose moved_a = a_T_b * expSE3(xi_b) * a_T_b.inverse();
  const Pose expected = expSE3(transformBodyTwist(a_T_b, xi_b));
  EXPECT_LT(positionDistance(moved_a, expected), 1e-15);
  EXPECT_LT(rotationDistance(moved_a, expected), 1e-14);
  const Twist same = transformBodyTwist(Pose::identity(), xi_b);
  EXPECT_EQ(same, xi_b) << "identity must leave the twist bit for bit";
}

}  // namespace
}  // namespace sonoservo
