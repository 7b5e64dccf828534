// constrainedDofs: the numerical rank of an interaction matrix, which the run report uses to tell
// "the pose is free along a direction the features do not see" from a pose error.
#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/core/pose_observability.hpp"

namespace sonoservo {
namespace {

Eigen::MatrixXd wellConditioned(int rows) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(rows, 6);
  L += 0.1 * Eigen::MatrixXd::Ones(rows, 6);  // full row rank for rows <= 6
  return L;
}

TEST(PoseObservability, RankOfFullAndShortFeatureSets) {
  EXPECT_EQ(constrainedDofs(wellConditioned(6)), 6);
  EXPECT_EQ(constrainedDofs(wellConditioned(5)), 5);
  EXPECT_EQ(constrainedDofs(wellConditioned(3)), 3);
  Eigen::MatrixXd stacked(10, 6);  // two sections: 10 rows still fix at most 6 DOF
  stacked << wellConditioned(5), wellConditioned(5) + 0.01 * Eigen::MatrixXd::Random(5, 6);
  EXPECT_EQ(constrainedDofs(stacked), 6);
}

TEST(PoseObservability, CoincidentRowsLoseADof) {
  Eigen::MatrixXd L = wellConditioned(6);
  L.row(5) = 2.0 * L.row(2);  // a symmetric section: one feature's row is another's
  EXPECT_EQ(constrainedDofs(L), 5);
  L.row(5) += 1e-3 * Eigen::RowVectorXd::Unit(6, 4);  // weakly but really independent
  EXPECT_EQ(constrainedDofs(L), 6);
}

TEST(PoseObservability, DegenerateInputsFixNothing) {
  EXPECT_EQ(constrainedDofs(Eigen::MatrixXd()), 0);
  EXPECT_EQ(constrainedDofs(Eigen::MatrixXd::Zero(6, 6)), 0);
  Eigen::MatrixXd L = wellConditioned(6);
  L(0, 0) = std::nan("");
  EXPECT_EQ(constrainedDofs(L), 0);
}

}  // namespace
}  // namespace sonoservo
