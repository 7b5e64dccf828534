// The estimators of the object's feature motion (core/motion_compensation.hpp): the Kalman filter
// follows a smooth rate, the periodic one predicts a breathing-like rate from the past periods;
// bad input is ignored; parameters are validated.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <iostream>
#include <random>

#include "sonoservo/core/motion_compensation.hpp"

namespace sonoservo {
namespace {

constexpr double kCompensationFramePeriod = 0.04;  // s, frames

MotionCompensationParameters kalmanParameters() {
  MotionCompensationParameters p;
  p.type = MotionCompensationParameters::Type::Kalman;
  return p;
}
MotionCompensationParameters periodicParameters(double period) {
  MotionCompensationParameters p;
  p.type = MotionCompensationParameters::Type::Periodic;
  p.period = period;
  return p;
}

// Two features: a breathing-like rate (4 s, two harmonics) in m/s and in rad/s, plus noise.
Eigen::VectorXd breathingRate(double t) {
  const double w = 2 * std::numbers::pi / 4.0;
  Eigen::VectorXd d(2);
  d << 0.004 * std::sin(w * t) + 0.001 * std::cos(2 * w * t), 0.02 * std::cos(w * t + 0.4);
  return d;
}

// RMS of (prediction half a frame ahead - truth) over the 4th period, after 3 periods of updates.
double predictionError(const MotionCompensationParameters& p, double noise) {
  auto estimator = makeFeatureMotionEstimator(p, 2);
  std::mt19937 random(3);
  std::normal_distribution<double> n(0.0, noise);
  double sum = 0;
  int count = 0;
  for (int k = 1; k <= 400; ++k) {
    const double t = k * kCompensationFramePeriod;
    Eigen::VectorXd z = breathingRate(t - 0.5 * kCompensationFramePeriod);  // the period's mean rate, about its middle
    z[0] += n(random) * 0.004;
    z[1] += n(random) * 0.02;
    estimator->update(t, z);
    if (k > 300) {
      const Eigen::VectorXd e =
          estimator->predict(t + 0.5 * kCompensationFramePeriod) - breathingRate(t + 0.5 * kCompensationFramePeriod);
      sum += e[0] * e[0] / (0.004 * 0.004) + e[1] * e[1] / (0.02 * 0.02);  // relative to the amplitudes
      ++count;
    }
  }
  return std::sqrt(sum / count);
}

TEST(MotionCompensation, NoneBuildsNoEstimator) { EXPECT_EQ(makeFeatureMotionEstimator({}, 5), nullptr); }

TEST(MotionCompensation, KalmanFollowsASmoothRate) {
  const double error = predictionError(kalmanParameters(), 0.0);
  std::cout << "kalman, noise-free: relative RMS prediction error " << error << "\n";
  EXPECT_LT(error, 0.06);  // measured 0.051: the default gain lags a 4 s sine by about 5 % of its amplitude
}

TEST(MotionCompensation, PeriodicPredictsABreathingRateThroughNoise) {
  const double periodic_error = predictionError(periodicParameters(4.0), 0.2);
  const double kalman_error = predictionError(kalmanParameters(), 0.2);
  std::cout << "20 % noise: relative RMS prediction error periodic " << periodic_error << ", kalman " << kalman_error
            << "\n";
  EXPECT_LT(periodic_error, 0.04);  // measured 0.035 (kalman 0.217)
  EXPECT_LT(periodic_error, 0.5 * kalman_error);
}

TEST(MotionCompensation, IgnoresBadInput) {
  for (const auto& p : {kalmanParameters(), periodicParameters(4.0)}) {
    auto estimator = makeFeatureMotionEstimator(p, 2);
    EXPECT_EQ(estimator->predict(1.0), Eigen::VectorXd::Zero(2));  // nothing measured yet
    EXPECT_TRUE(estimator->update(0.04, breathingRate(0.02)));
    const Eigen::VectorXd before = estimator->predict(0.06);
    EXPECT_FALSE(estimator->update(0.08, Eigen::VectorXd::Constant(2, std::nan(""))));
    EXPECT_FALSE(estimator->update(0.08, Eigen::VectorXd::Zero(3)));
    EXPECT_EQ(estimator->predict(0.06), before);
  }
}

TEST(MotionCompensation, ValidatesItsParameters) {
  MotionCompensationParameters p = kalmanParameters();
  p.measurement_sigma = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = periodicParameters(-1.0);
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = periodicParameters(4.0);
  p.harmonics = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = periodicParameters(4.0);
  p.forgetting = 1.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_THROW(parseCompensationType("lms"), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo
