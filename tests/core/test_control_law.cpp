#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "sonoservo/core/control_law.hpp"

namespace sonoservo {
namespace {

Eigen::MatrixXd randomMatrix(int rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd L(rows, 6);
  for (int i = 0; i < L.size(); ++i) L.data()[i] = n(rng);
  return L;
}

TEST(ControlLaw, ErrorDecaysExponentiallyOnALinearModel) {
  // With s_dot = L v exact, each period multiplies e by (1 - gain T) (METHOD 6).
  const double gain = 0.7, T = 0.04;
  ControlLaw law({gain, 1e8, 1e9, 1e9});
  for (int k : {3, 5, 6}) {
    const Eigen::MatrixXd L = randomMatrix(k, 11 + k);
    Eigen::VectorXd e = Eigen::VectorXd::LinSpaced(k, -0.01, 0.02);
    const Eigen::VectorXd e0 = e;
    for (int it = 0; it < 50; ++it) {
      const ControlCommand c = law.compute(L, e);
      ASSERT_EQ(c.status, ControlStatus::Ok);
      e += T * L * c.velocity;
    }
    EXPECT_LT((e - std::pow(1 - gain * T, 50) * e0).norm(), 1e-12) << k;
  }
}

TEST(ControlLaw, FiveRowsUseTheRightPseudoInverse) {
  const Eigen::MatrixXd L = randomMatrix(5, 3);
  Eigen::VectorXd e(5);
  e << 0.01, -0.02, 0.005, 0.0, 0.03;
  const ControlCommand c = ControlLaw({1.0, 1e8, 1e9, 1e9}).compute(L, e);
  const Eigen::VectorXd expected = -L.transpose() * (L * L.transpose()).inverse() * e;  // (5.3)
  EXPECT_LT((c.velocity - expected).norm(), 1e-12);
}

TEST(ControlLaw, RankDeficientMatrixGivesZeroVelocityAndFault) {
  Eigen::MatrixXd L = randomMatrix(5, 4);
  L.row(4) = 2.0 * L.row(1);  // dependent features
  const ControlCommand c = ControlLaw().compute(L, Eigen::VectorXd::Ones(5));
  EXPECT_EQ(c.status, ControlStatus::Fault);
  EXPECT_TRUE(c.velocity.isZero());
  EXPECT_NE(c.reason.find("ill-conditioned"), std::string::npos);
}

TEST(ControlLaw, IllConditionedMatrixIsRejected) {
  Eigen::MatrixXd L = randomMatrix(6, 5);
  L.row(5) = L.row(0) + 1e-10 * L.row(2);
  const ControlCommand c = ControlLaw().compute(L, Eigen::VectorXd::Ones(6));
  EXPECT_EQ(c.status, ControlStatus::Fault);
  EXPECT_TRUE(c.velocity.isZero());
  EXPECT_GT(c.condition_number, 1e8);
}

TEST(ControlLaw, ConditioningIgnoresTheUnitsOfFeaturesAndVelocities) {
  // A well-conditioned L in mixed units: a row in dimensionless units 1e4 times larger (phi2 on an
  // organ-sized section) and rotation columns 1e-2 times smaller (m per rad): raw cond >> 1e8.
  Eigen::MatrixXd L = randomMatrix(6, 8);
  const double base = equilibratedConditionNumber(L);
  L.row(5) *= 1e4;
  L.rightCols(3) *= 1e-2;
  L.row(0) *= 1e-3;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(L);
  EXPECT_GT(svd.singularValues()[0] / svd.singularValues()[5], 1e8);
  EXPECT_LT(equilibratedConditionNumber(L), 10 * base);
  const Eigen::VectorXd e = Eigen::VectorXd::LinSpaced(6, -0.01, 0.02);
  const ControlCommand c = ControlLaw({0.7, 1e6, 1e9, 1e9}).compute(L, e);
  ASSERT_EQ(c.status, ControlStatus::Ok) << c.reason;
  EXPECT_LT((L * c.velocity + 0.7 * e).norm(), 1e-9);  // still the plain inverse (5.3)
  // Dependent features stay a fault however they are scaled.
  L.row(4) = 1e3 * L.row(1);
  EXPECT_EQ(ControlLaw().compute(L, e).status, ControlStatus::Fault);
  EXPECT_EQ(equilibratedConditionNumber(Eigen::MatrixXd::Zero(6, 6)), INFINITY);
}

TEST(ControlLaw, NonFiniteInputsGiveFault) {
  Eigen::MatrixXd L = randomMatrix(5, 6);
  Eigen::VectorXd e = Eigen::VectorXd::Ones(5);
  e[2] = std::nan("");
  EXPECT_EQ(ControlLaw().compute(L, e).status, ControlStatus::Fault);
  L(0, 0) = INFINITY;
  EXPECT_EQ(ControlLaw().compute(L, Eigen::VectorXd::Ones(5)).status, ControlStatus::Fault);
  EXPECT_TRUE(ControlLaw().compute(L, Eigen::VectorXd::Ones(4)).velocity.isZero());
}

TEST(ControlLaw, SaturationScalesTheWholeTwist) {
  const Eigen::MatrixXd L = Eigen::MatrixXd::Identity(6, 6);
  Eigen::VectorXd e(6);
  e << 1, 0, 0, 0, 0, 0.1;
  const ControlCommand c = ControlLaw({1.0, 1e8, 0.05, 1.0}).compute(L, e);
  EXPECT_EQ(c.status, ControlStatus::Saturated);
  EXPECT_NEAR(c.velocity.head<3>().norm(), 0.05, 1e-15);
  EXPECT_NEAR(c.velocity[5] / c.velocity[0], 0.1, 1e-15);  // direction kept
}

TEST(ControlLaw, InvalidParametersAreNamed) {
  try {
    ControlLaw({-1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.gain"), std::string::npos);
  }
}

}  // namespace
}  // namespace sonoservo
