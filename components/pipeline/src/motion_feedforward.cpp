#include "sonoservo/pipeline/motion_feedforward.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo::pipeline {

MotionFeedforward::MotionFeedforward(const MotionCompensationParameters& parameters, int features, double period,
                                     double gain)
    : estimator_(makeFeatureMotionEstimator(parameters, features)),
      period_(period),
      gain_(gain),
      last_estimate_(Eigen::VectorXd::Zero(features)) {
  if (!(period > 0.0) || !std::isfinite(period)) throw std::invalid_argument("compensation: period must be > 0");
  if (!(gain > 0.0) || !std::isfinite(gain)) throw std::invalid_argument("compensation: gain must be > 0");
}

Eigen::VectorXd MotionFeedforward::lawError(std::uint64_t sequence, const Eigen::VectorXd& error,
                                            const std::optional<Twist>& measured_twist) {
  if (!estimator_ || error.size() != estimator_->size()) return error;
  const double now = static_cast<double>(sequence) * period_;
  if (previous_ && sequence > previous_->sequence && previous_->error.size() == error.size()) {
    const double dt = static_cast<double>(sequence - previous_->sequence) * period_;
    const Twist v = measured_twist && measured_twist->allFinite() ? *measured_twist : previous_->command;
    estimator_->update(now, (error - previous_->error) / dt - previous_->L * v);  // d_k (§6.3)
  }
  // The command acts until the next frame: the motion predicted over that period, at its middle.
  last_estimate_ = estimator_->predict(now + 0.5 * period_);
  if (!last_estimate_.allFinite()) last_estimate_.setZero();
  return error + last_estimate_ / gain_;
}

void MotionFeedforward::sent(std::uint64_t sequence, const Eigen::VectorXd& error, const Eigen::MatrixXd& L,
                             const Twist& command) {
  if (!estimator_) return;
  previous_ = Previous{sequence, error, L, command};
}

}  // namespace sonoservo::pipeline
