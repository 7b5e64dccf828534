#pragma once
// The virtual probe's motion between two frames of the simulated loop. Floating (no `contact:`):
// one exact step of the frame's twist for the period (METHOD 1.4), as before. In contact: steps at
// the force sensor's rate (the robot rate), each sampling the sensor under the contact of the probe
// as it is and, under force control (`force:`), running the force loop: vision's twist with the
// force axis replaced (METHOD 10.4). With a hand-eye error (`hand_eye.error`) the twist the
// controller means for the probe is sent to the flange through its estimate of the transform, so
// the probe moves with Ad(probe_T_believed) of it, and the controller's idea of the probe pose
// (its odometry) is the true pose times probe_T_believed. Private to the simulator.
#include <cmath>
#include <optional>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/core/force_loop.hpp"
#include "sonoservo/hardware/simulated/contact_model.hpp"
#include "sonoservo/hardware/simulated/force_sensor.hpp"
#include "sonoservo/results/force_stats.hpp"

namespace sonoservo::sim {

using results::ForceStats;

class ProbeMotion {
 public:
  explicit ProbeMotion(const config::Scenario& scenario);

  const Pose& pose() const { return pose_; }  ///< the true world_T_probe
  /// world_T_probe as the controller believes it (the robot's flange pose times its hand-eye
  /// estimate): the true pose when the estimate is exact.
  Pose believedPose() const { return exact_hand_eye_ ? pose_ : pose_ * probe_T_believed_; }
  bool inContactWorld() const { return contact_.has_value(); }
  /// The force sensor's sample at `time` (s) for the probe as it is now; empty without contact.
  std::optional<Vector6d> reading(double time) const;
  /// Moves the probe for one frame period from `time` under the vision twist; returns the twist
  /// of the first robot step (what the frame sent). `servo`: the samples count in the servo
  /// phase's force statistics.
  Twist advance(const Twist& vision, double time, bool servo);
  /// The force loop (nullptr without `force:`).
  ForceLoop* forceLoop() { return force_ ? &*force_ : nullptr; }
  /// Statistics since the last take, then reset.
  ForceStats takeStats();

 private:
  int robotSteps() const;
  /// The true probe's twist when the controller sends `twist` for the probe it believes in.
  Twist trueTwist(const Twist& twist) const {
    return exact_hand_eye_ ? twist : transformBodyTwist(probe_T_believed_, twist);
  }

  double period_;
  Pose pose_;
  Pose probe_T_believed_;  ///< true flange_T_probe^-1 * the controller's estimate
  bool exact_hand_eye_ = true;
  Twist twist_ = Twist::Zero();  ///< the probe's twist over the last robot step
  std::optional<hardware::simulated::ContactModel> contact_;
  std::optional<hardware::simulated::SimulatedForceSensor> sensor_;
  std::optional<ForceLoop> force_;
  ForceStats stats_;
};

}  // namespace sonoservo::sim
