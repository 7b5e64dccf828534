#pragma once
// The servo's motion compensation (core/motion_compensation.hpp) between frames: measures the
// object's part of de/dt from consecutive servo frames, and gives the control law the error
// e + d^ / lambda, so that v = -lambda L+ e - L+ d^. A frame that is not a servo frame (open loop,
// hold, fault, a new target) interrupts the measurement: the next servo frame starts it afresh.
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "sonoservo/core/motion_compensation.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::pipeline {

class MotionFeedforward {
 public:
  /// `period`: s between frames of consecutive sequence numbers; `gain`: lambda (1/s).
  /// Throws std::invalid_argument for bad parameters.
  MotionFeedforward(const MotionCompensationParameters& parameters, int features, double period, double gain);

  bool enabled() const { return estimator_ != nullptr; }
  /// The error the law should see this frame. `measured_twist`: the probe's twist over the last
  /// period from odometry, if the driver has it (else the twist last sent is used).
  Eigen::VectorXd lawError(std::uint64_t sequence, const Eigen::VectorXd& error,
                           const std::optional<Twist>& measured_twist);
  /// The command this servo frame sends.
  void sent(std::uint64_t sequence, const Eigen::VectorXd& error, const Eigen::MatrixXd& L, const Twist& command);
  void interrupt() { previous_.reset(); }
  /// d^ used by the last lawError (zero when disabled or not yet measured).
  const Eigen::VectorXd& lastEstimate() const { return last_estimate_; }

 private:
  struct Previous {
    std::uint64_t sequence;
    Eigen::VectorXd error;
    Eigen::MatrixXd L;
    Twist command;
  };
  std::unique_ptr<FeatureMotionEstimator> estimator_;
  double period_, gain_;
  std::optional<Previous> previous_;
  Eigen::VectorXd last_estimate_;
};

}  // namespace sonoservo::pipeline
