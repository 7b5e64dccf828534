#pragma once
// A simulated robot holding the probe. read(time, ...) integrates the flange up to `time` in whole
// internal steps (METHOD 1.4, exact exponential map per step) under velocity and acceleration
// limits; write() sets the twist it moves toward from then on. The probe sits on the flange through
// flange_T_probe: commands and readings are probe-frame, the motion is the flange's (identity:
// the probe frame is the flange). Like a real driver it only knows an estimate of that transform
// (flange_T_probe_estimate, default exact): a command is turned into a flange motion and the
// reported pose is computed through the estimate, while the probe itself (truePose(), where a
// simulated scanner images and the body is touched) sits at the true transform. With a body to
// touch, each reading carries the force sensor's sample of the contact wrench at the probe (true
// probe frame: the sensor is on the probe). Deterministic for a given sequence of calls; time
// comes only from the loop that calls read and write (no clock of its own).
#include <optional>

#include "sonoservo/config/world_config.hpp"
#include "sonoservo/hardware/robot_driver.hpp"
#include "sonoservo/hardware/simulated/contact_model.hpp"
#include "sonoservo/hardware/simulated/force_sensor.hpp"

namespace sonoservo::hardware::simulated {

struct SimulatedRobotOptions {
  Pose start_pose;                              ///< world_T_probe at configure
  Pose flange_T_probe;                          ///< true hand-eye transform (identity: probe at the flange)
  std::optional<Pose> flange_T_probe_estimate;  ///< what the driver believes (empty: flange_T_probe)
  double step = 1e-3;                           ///< s, internal integration step (1 kHz)
  double max_linear_velocity = 0.2;             ///< m/s, norm of the probe's (vx, vy, vz)
  double max_angular_velocity = 2.0;            ///< rad/s, norm of (wx, wy, wz)
  double max_linear_acceleration = 10.0;        ///< m/s^2
  double max_angular_acceleration = 100.0;      ///< rad/s^2
  /// The body the probe touches (contact_model.hpp) and the force/torque sensor that measures it
  /// (force_sensor.hpp): with a body, every read carries the sensor's sample of the contact wrench.
  std::optional<config::ContactSettings> contact;
  config::ForceSensorSettings force_sensor;
  /// Throws std::invalid_argument naming the bad option (non-positive, non-finite pose, ...).
  void validate() const;
};

class SimulatedRobot : public RobotDriver {
 public:
  /// Throws std::invalid_argument (validate()).
  explicit SimulatedRobot(const SimulatedRobotOptions& options);

  /// Integrates to `time` (the first read after configure starts the simulated clock). Moves in
  /// every state: an inactive robot decelerates to rest at its acceleration limits.
  Status read(double time, double period) override;
  const RobotReading& reading() const override { return reading_; }
  /// Integrates to `time`, then moves toward command() (clamped to the velocity limits) if active,
  /// toward rest otherwise.
  Status write(double time, double period) override;
  RobotDescription description() const override { return {believed(), contact_.has_value()}; }
  std::string name() const override { return "simulated"; }

  const SimulatedRobotOptions& options() const { return options_; }
  /// The start pose of the next configure (a scenario read at configure time). Throws
  /// std::invalid_argument for a pose that is not a finite rigid transform.
  void setStartPose(const Pose& world_T_probe);
  /// The body, sensor and hand-eye transforms of the next configure (a scenario read at configure
  /// time): options() with these fields replaced. Throws std::invalid_argument (validate()).
  void setWorld(const std::optional<config::ContactSettings>& contact, const config::ForceSensorSettings& sensor,
                const Pose& flange_T_probe, const std::optional<Pose>& flange_T_probe_estimate);
  /// Where the probe really is (world_T_flange * the true flange_T_probe); reading().world_T_probe
  /// is the pose the driver reports through its estimate.
  Pose truePose() const { return world_T_flange_ * options_.flange_T_probe; }
  /// Time at which the probe last came to rest after moving; NaN if never.
  double lastStopTime() const { return last_stop_time_; }

 protected:
  Status onConfigure() override;   ///< back to start_pose, at rest
  Status onActivate() override;    ///< a command from before never resumes motion
  Status onDeactivate() override;  ///< toward rest
  void onError() override;         ///< toward rest

 private:
  void advanceTo(double time);
  void stepOnce();
  Twist limitVelocity(const Twist& twist) const;
  double simulatedTime() const;  ///< a whole number of steps past the start
  void updateReading();
  void applyOptions(const SimulatedRobotOptions& options);
  Pose believed() const { return options_.flange_T_probe_estimate.value_or(options_.flange_T_probe); }

  SimulatedRobotOptions options_;
  bool started_ = false;
  double start_time_ = 0.0;
  long long steps_ = 0;
  Pose world_T_flange_;
  Twist twist_ = Twist::Zero();   ///< probe body-frame twist now
  Twist target_ = Twist::Zero();  ///< probe body-frame twist it moves toward
  RobotReading reading_;
  double last_stop_time_;
  std::optional<ContactModel> contact_;
  std::optional<SimulatedForceSensor> sensor_;
};

}  // namespace sonoservo::hardware::simulated
