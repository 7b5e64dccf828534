// The SLS and stabilised RLS kernels (METHOD 9.7, 9.8) against independent batch solutions
// (QR of the stacked, weighted regression), and the bound the stabilisation puts on F.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "sonoservo/estimation/least_squares.hpp"
#include "sonoservo/estimation/normal_estimator.hpp"

namespace sonoservo::estimation {
namespace {

// Random same-index samples of a curved-line problem in {Ri}: points (x, y, z), metres.
std::vector<Eigen::Vector3d> randomPoints(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-0.03, 0.03);
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < count; ++k) points.emplace_back(uniform(rng), uniform(rng), uniform(rng));
  return points;
}

// Regressor row of (4.15) in the thesis's order for one equation: x = [z^2 z 1] (eta2 eta1 eta0).
Eigen::RowVector3d curveRow(const Eigen::Vector3d& p, double scale) {
  const double z = p.z() / scale;
  return {z * z, z, 1.0};
}

EstimationFrame singlePointFrame(const Eigen::Vector3d& p) {
  EstimationFrame frame;
  frame.points_initial = p;
  frame.image_tangents = Eigen::Vector2d(1.0, 0.0);
  return frame;
}

// Batch weighted LS by QR on stacked rows sqrt(w_k) [phi_k], independent of the kernels.
Eigen::Matrix<double, 3, 2> batchCurveFit(const std::vector<Eigen::Vector3d>& points, double scale,
                                          const std::vector<double>& weights, double prior_weight = 0.0) {
  const int rows = static_cast<int>(points.size()) + (prior_weight > 0 ? 3 : 0);
  Eigen::MatrixXd design = Eigen::MatrixXd::Zero(rows, 3), target = Eigen::MatrixXd::Zero(rows, 2);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double s = std::sqrt(weights[k]);
    design.row(static_cast<Eigen::Index>(k)) = s * curveRow(points[k], scale);
    target.row(static_cast<Eigen::Index>(k)) = s * points[k].head<2>().transpose() / scale;
  }
  if (prior_weight > 0)
    design.bottomRows(3) = std::sqrt(prior_weight) * Eigen::Matrix3d::Identity();  // prior Theta0 = 0
  return design.colPivHouseholderQr().solve(target);
}

Eigen::VectorXd thesisOrder(const Eigen::Matrix<double, 3, 2>& theta) {
  return (Eigen::VectorXd(6) << theta(0, 0), theta(0, 1), theta(1, 0), theta(1, 1), theta(2, 0), theta(2, 1))
      .finished();
}

TEST(SlidingLeastSquares, EqualsBatchWeightedLsWhenWellExcited) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::CurvedLine);
  p.start_up = StartUp::SlsOnly;
  p.n_ls = 8;
  p.beta = 0.9;
  auto estimator = makeNormalEstimator(Method::CurvedLine, p, 1);
  const std::vector<Eigen::Vector3d> points = randomPoints(20, 11);
  for (const Eigen::Vector3d& point : points) estimator->update(singlePointFrame(point));
  // Window = last 8 samples, weights beta^(k-i) / m_i^2 (4.26, 4.27).
  std::vector<Eigen::Vector3d> window(points.end() - 8, points.end());
  std::vector<double> weights;
  for (int j = 0; j < 8; ++j) {
    const double m =
        (curveRow(window[j], p.length_scale).transpose() * curveRow(window[j], p.length_scale)).cwiseAbs().maxCoeff();
    weights.push_back(std::pow(p.beta, 7 - j) / (m * m));
  }
  const Eigen::VectorXd expected = thesisOrder(batchCurveFit(window, p.length_scale, weights));
  EXPECT_LT((estimator->parameterVector(0) - expected).norm(), 1e-8 * expected.norm());
}

TEST(SlidingLeastSquares, KeepsPreviousValueInUnexcitedDirections) {
  // Gam of rank 1 (a single direction d): Theta moves along d only (4.30).
  const Eigen::Vector3d d = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const Eigen::Matrix3d gamma = 4.0 * d * d.transpose();
  Eigen::Matrix<double, 3, 2> moment, previous;
  moment << 1, 2, 3, 4, 5, 6;
  previous << -1, 0.5, 2, 0, 1, -3;
  moment = d * (d.transpose() * moment);  // consistent data lies in range(Gam)
  const Eigen::Matrix<double, 3, 2> theta = slsSolve(gamma, moment, previous, 1e-10);
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - d * d.transpose();
  EXPECT_LT((across * (theta - previous)).norm(), 1e-12);                           // unexcited part kept
  EXPECT_LT((d.transpose() * theta - d.transpose() * moment / 4.0).norm(), 1e-12);  // excited part solved
  // Gam = 0 keeps everything (l = 0).
  EXPECT_EQ(slsSolve(Eigen::Matrix3d::Zero().eval(), moment, previous, 1e-10), previous);
  // epsilon0 >= 1 keeps only the largest direction updated, like a rank-1 Gam.
  const Eigen::Matrix3d full = gamma + 1e-3 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix<double, 3, 2> thresholded = slsSolve(full, moment, previous, 0.5);
  EXPECT_LT((across * (thresholded - previous)).norm(), 1e-9);
}

TEST(StabilisedRls, WithBetaOneEqualsBatchLsWithPrior) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::CurvedLine);
  p.start_up = StartUp::RecursiveOnly;
  p.beta = 1.0;  // no forgetting and no stabilisation term (METHOD 9.7)
  p.f0 = 50.0;
  auto estimator = makeNormalEstimator(Method::CurvedLine, p, 1);
  const std::vector<Eigen::Vector3d> points = randomPoints(30, 5);
  for (const Eigen::Vector3d& point : points) estimator->update(singlePointFrame(point));
  // RLS from Theta0 = 0, F0 = f0 I minimises sum |Y - Phi^T Theta|^2 + |Theta|^2 / f0.
  const Eigen::VectorXd expected =
      thesisOrder(batchCurveFit(points, p.length_scale, std::vector<double>(points.size(), 1.0), 1.0 / p.f0));
  EXPECT_LT((estimator->parameterVector(0) - expected).norm(), 1e-9 * expected.norm());
}

TEST(StabilisedRls, KernelMatchesGainFormOfThesis) {
  // (4.8) written with F explicitly: Theta + F Phi (Y - Phi^T Theta), F = (F^-1)^-1.
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity() * 0.2;
  Eigen::Matrix<double, 3, 2> theta = Eigen::Matrix<double, 3, 2>::Constant(0.3);
  const Eigen::Vector3d phi(0.7, -1.2, 1.0);
  const Eigen::Vector2d y(0.4, -2.0);
  const double beta = 0.8, beta0 = 0.01;
  const Eigen::Matrix3d expected_information =
      beta * information + phi * phi.transpose() + (1 - beta) * beta0 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix<double, 3, 2> expected_theta =
      theta + expected_information.inverse() * phi * (y.transpose() - phi.transpose() * theta);
  stabilisedRlsUpdate(information, theta, Eigen::Matrix3d(phi * phi.transpose()),
                      Eigen::Matrix<double, 3, 2>(phi * y.transpose()), beta, beta0);
  EXPECT_LT((information - expected_information).norm(), 1e-14);
  EXPECT_LT((theta - expected_theta).norm(), 1e-13);
}

// 500 frames of a motionless probe: every frame repeats the same sample, so only one direction
// of Theta space is excited. The stabilisation keeps F <= 1/beta0; without it F grows like beta^-k.
double covarianceAfterStillFrames(double beta0, int frames) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::CurvedLine);
  p.beta0 = beta0;
  auto estimator = makeNormalEstimator(Method::CurvedLine, p, 1);
  const std::vector<Eigen::Vector3d> points = randomPoints(p.n_ls, 9);
  for (const Eigen::Vector3d& point : points) estimator->update(singlePointFrame(point));  // excited start-up
  double worst = 0.0;
  for (int k = 0; k < frames; ++k) {
    estimator->update(singlePointFrame(points.back()));
    EXPECT_TRUE(estimator->stateFinite());
    worst = std::max(worst, estimator->maxCovariance());
  }
  return worst;
}

TEST(StabilisedRls, CovarianceStaysBoundedDuring500StillFrames) {
  const EstimatorParameters p = EstimatorParameters::defaultsFor(Method::CurvedLine);
  const double bound = 1.0 / p.effectiveBeta0();  // F^-1 >= beta0 I in the limit (METHOD 9.7)
  const double worst = covarianceAfterStillFrames(p.effectiveBeta0(), 500);
  EXPECT_LE(worst, bound * (1.0 + 1e-6));  // approached from below; eigen-solver rounding
  EXPECT_GT(worst, 0.5 * bound);           // the unexcited directions really rely on the stabilisation
  // Contrast: a negligible beta0 lets F blow up by orders of magnitude in the same still period.
  EXPECT_GT(covarianceAfterStillFrames(1e-30, 500), 1e6 * bound);
}

TEST(Kalman, CovarianceStaysBoundedWithoutExcitation) {
  // The random walk grows with the distance a point slides (kalman_process_sigma per length_scale):
  // a point sliding at constant depth iz brings the same regressor every frame, so the unexcited
  // directions grow like k (q d)^2 until the cap keeps lambda_max <= n f0.
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::Kalman);
  p.kalman_process_sigma = 1.0;
  p.f0 = 50.0;
  p.beta0 = 1e-3;
  auto estimator = makeNormalEstimator(Method::Kalman, p, 1);
  const std::vector<Eigen::Vector3d> points = randomPoints(p.n_ls, 2);
  for (const Eigen::Vector3d& point : points) estimator->update(singlePointFrame(point));
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    estimator->update(singlePointFrame(points.back() + Eigen::Vector3d(0.002 * (k % 2), 0.0, 0.0)));
    ASSERT_TRUE(estimator->stateFinite());
    worst = std::max(worst, estimator->maxCovariance());
  }
  EXPECT_LE(worst, 3.0 * p.f0 * (1 + 1e-9));  // n = 3 per block
  EXPECT_GT(worst, 0.5 * p.f0);               // the cap, not the data, is what bounds it
}

TEST(Kalman, StillProbeAddsNoCovariance) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(Method::Kalman);
  auto estimator = makeNormalEstimator(Method::Kalman, p, 1);
  const std::vector<Eigen::Vector3d> points = randomPoints(p.n_ls + 1, 2);
  for (const Eigen::Vector3d& point : points) estimator->update(singlePointFrame(point));
  const double after_start_up = estimator->maxCovariance();
  for (int k = 0; k < 500; ++k) estimator->update(singlePointFrame(points.back()));
  EXPECT_LE(estimator->maxCovariance(), after_start_up * (1 + 1e-9));
}

}  // namespace
}  // namespace sonoservo::estimation
