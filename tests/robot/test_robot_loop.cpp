// The robot loop (DDS-free): read -> shape -> write over a RobotDriver. The watchdog brings the
// probe to rest within its budget when commands stop, a fresh command resumes, an inactive robot
// refuses motion, and a driver that fails faults the loop and stays at rest until configured.
#include "sonoservo/robot/robot_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "sonoservo/hardware/simulated/simulated_robot.hpp"

namespace sonoservo::robot {
namespace {

using hardware::simulated::SimulatedRobot;
using hardware::simulated::SimulatedRobotOptions;

Twist twistOf(double vx, double wz) {
  Twist t = Twist::Zero();
  t(0) = vx;
  t(5) = wz;
  return t;
}

/// A loop over the simulated robot, cycled at 500 Hz on a manual clock.
struct Rig {
  explicit Rig(SimulatedRobotOptions o = {}, RobotLoopSettings s = {}) : loop(std::make_unique<SimulatedRobot>(o), s) {
    EXPECT_TRUE(loop.configure().ok());
    EXPECT_TRUE(loop.activate().ok());
    loop.cycle(now, period);
  }
  const RobotLoopState& tick() {
    now += period;
    return loop.cycle(now, period);
  }
  RobotLoop loop;
  double now = 50.0, period = 0.002;
};

TEST(RobotLoop, FollowsAFreshCommand) {
  Rig rig;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(rig.loop.submit(twistOf(0.05, 0.5), rig.now));
    rig.tick();
  }
  const RobotLoopState& s = rig.loop.state();
  EXPECT_EQ(s.mode, RobotMode::Active);
  EXPECT_TRUE(s.reading.twist.isApprox(twistOf(0.05, 0.5), 1e-12));
  EXPECT_TRUE(s.commanded.isApprox(twistOf(0.05, 0.5), 0.0));
}

// The patient's budget: full speed, then the stream stops; rest within timeout + deceleration
// (+ one period and one step of quantisation).
TEST(RobotLoop, WatchdogBringsTheProbeToRestWithinTheBudget) {
  SimulatedRobotOptions o;  // 0.2 m/s, 2 rad/s; 10 m/s^2, 100 rad/s^2: 20 ms to rest
  RobotLoopSettings s;      // 20 ms
  Rig rig(o, s);
  const Twist fastest = twistOf(o.max_linear_velocity, o.max_angular_velocity);
  for (int i = 0; i < 100; ++i) {
    rig.loop.submit(fastest, rig.now);
    rig.tick();
  }
  ASSERT_TRUE(rig.loop.state().reading.twist.isApprox(fastest, 1e-12));
  const double last_command = rig.now - rig.period;
  double stopped_at = NAN;
  for (int i = 0; i < 100 && std::isnan(stopped_at); ++i)
    if (rig.tick().reading.at_rest) stopped_at = rig.now;
  ASSERT_FALSE(std::isnan(stopped_at)) << "never came to rest";
  EXPECT_EQ(rig.loop.state().mode, RobotMode::WatchdogStop);
  EXPECT_TRUE(rig.loop.state().commanded.isZero(0.0));
  const double delay = stopped_at - last_command;
  EXPECT_GT(delay, s.command_timeout + 0.019) << "stopped before timeout + deceleration";
  EXPECT_LE(delay, s.command_timeout + 0.020 + 2 * rig.period + 1e-9);
}

TEST(RobotLoop, FreshCommandAfterAWatchdogStopResumes) {
  Rig rig;
  rig.loop.submit(twistOf(0.01, 0), rig.now);
  for (int i = 0; i < 20; ++i) rig.tick();
  ASSERT_EQ(rig.loop.state().mode, RobotMode::WatchdogStop);
  rig.loop.submit(twistOf(0.01, 0), rig.now);
  for (int i = 0; i < 3; ++i) rig.tick();
  EXPECT_EQ(rig.loop.state().mode, RobotMode::Active);
  EXPECT_NEAR(rig.loop.state().reading.twist(0), 0.01, 1e-12);
}

TEST(RobotLoop, InactiveRobotRefusesMotionAndForgetsOldCommands) {
  Rig rig;
  ASSERT_TRUE(rig.loop.deactivate().ok());
  EXPECT_FALSE(rig.loop.submit(twistOf(0.01, 0), rig.now)) << "accepted while inactive";
  for (int i = 0; i < 20; ++i) rig.tick();
  EXPECT_EQ(rig.loop.state().mode, RobotMode::Disabled);
  EXPECT_TRUE(rig.loop.state().reading.at_rest);
  ASSERT_TRUE(rig.loop.activate().ok());
  EXPECT_FALSE(rig.loop.submit(twistOf(NAN, 0), rig.now));
  EXPECT_FALSE(rig.loop.submit(twistOf(0, INFINITY), rig.now));
  for (int i = 0; i < 20; ++i) rig.tick();
  EXPECT_TRUE(rig.loop.state().reading.at_rest);
  EXPECT_EQ(rig.loop.state().mode, RobotMode::Active);
}

/// A driver whose read or write fails on demand (a robot controller that drops the connection).
class FlakyRobot : public hardware::RobotDriver {
 public:
  bool fail_read = false, fail_write = false;
  bool sensor = false;                     ///< description().has_force_sensor
  std::optional<hardware::Wrench> wrench;  ///< what each read measures
  bool sensor_stalled = false;             ///< the wrench keeps the time of its last fresh sample
  int errors = 0;
  hardware::Status read(double time, double) override {
    if (fail_read) return hardware::Status::failure("connection lost");
    reading_.time = time;
    reading_.wrench = wrench;
    if (!sensor_stalled) reading_.wrench_time = time;
    return {};
  }
  const hardware::RobotReading& reading() const override { return reading_; }
  hardware::Status write(double, double) override {
    if (fail_write) return hardware::Status::failure("command rejected by the controller");
    sent = command();
    return {};
  }
  hardware::RobotDescription description() const override { return {Pose{}, sensor}; }
  std::string name() const override { return "flaky"; }
  Twist sent = Twist::Zero();

 protected:
  void onError() override { ++errors; }

 private:
  hardware::RobotReading reading_;
};

TEST(RobotLoop, DriverFailureFaultsTheLoopUntilConfiguredAgain) {
  auto owned = std::make_unique<FlakyRobot>();
  FlakyRobot& robot = *owned;
  RobotLoop loop(std::move(owned), {});
  ASSERT_TRUE(loop.configure().ok());
  ASSERT_TRUE(loop.activate().ok());
  loop.submit(twistOf(0.01, 0), 1.0);
  loop.cycle(1.0, 0.002);
  EXPECT_TRUE(robot.sent.isApprox(twistOf(0.01, 0), 0.0));
  robot.fail_write = true;
  const RobotLoopState& s = loop.cycle(1.002, 0.002);
  EXPECT_EQ(s.mode, RobotMode::Fault);
  EXPECT_NE(s.fault.find("command rejected by the controller"), std::string::npos) << s.fault;
  EXPECT_EQ(robot.errors, 1) << "the driver's onError brings it to rest";
  EXPECT_EQ(robot.deviceState(), hardware::DeviceState::Unconfigured);
  EXPECT_FALSE(loop.submit(twistOf(0.01, 0), 1.003)) << "a faulted robot accepts no command";
  robot.fail_write = false;
  EXPECT_EQ(loop.cycle(1.004, 0.002).mode, RobotMode::Fault) << "a fault holds until configured";
  // The component goes down (deactivate, cleanup) and up again (configure, activate).
  EXPECT_TRUE(loop.deactivate().ok());
  EXPECT_TRUE(loop.cleanup().ok());
  ASSERT_TRUE(loop.configure().ok());
  ASSERT_TRUE(loop.activate().ok());
  EXPECT_EQ(loop.cycle(1.006, 0.002).mode, RobotMode::Active);
  EXPECT_TRUE(robot.sent.isZero(0.0)) << "no command survives the fault";
  robot.fail_read = true;
  EXPECT_EQ(loop.cycle(1.008, 0.002).mode, RobotMode::Fault);
  EXPECT_NE(loop.state().fault.find("connection lost"), std::string::npos);
}

// Hybrid force/vision control between read and write (METHOD 10.4): a probe 2 mm above a skin of
// 1000 N/m at the origin (normal -Y, tissue at +Y) approaches along +Y, then holds 2 N (2 mm deep)
// while the vision's vx passes and its vy is replaced by the force law.
struct ContactRig {
  static SimulatedRobotOptions robot() {
    SimulatedRobotOptions o;
    o.start_pose.translation = Eigen::Vector3d(0, -0.002, 0);
    o.contact.emplace();
    o.force_sensor.force_noise = 0.0;
    o.force_sensor.torque_noise = 0.0;
    return o;
  }
  static RobotLoopSettings settings() {
    RobotLoopSettings s;
    s.force.emplace();  // 2 N, gain 0.01 (m/s)/N, max 8 N, approach 5 mm/s
    return s;
  }
  explicit ContactRig(SimulatedRobotOptions o = robot(), RobotLoopSettings s = settings())
      : loop(std::make_unique<SimulatedRobot>(o), s) {
    EXPECT_TRUE(loop.configure().ok());
    EXPECT_TRUE(loop.activate().ok());
  }
  const RobotLoopState& tick(const Twist& vision) {
    now += period;
    loop.submit(vision, now);
    return loop.cycle(now, period);
  }
  RobotLoop loop;
  double now = 10.0, period = 0.001;
};

TEST(RobotLoop, ForceControlApproachesThenHoldsTheDesiredForce) {
  ContactRig rig;
  Twist vision = Twist::Zero();
  vision(0) = 0.002;  // lateral, from vision
  vision(1) = 0.05;   // the force axis: ignored
  int approach_cycles = 0;
  while (rig.tick(vision).force->phase == ForcePhase::Approach && approach_cycles < 5000) ++approach_cycles;
  // 2 mm of air and 2 mm into the tissue at 5 mm/s: 0.8 s (damping 0 here).
  EXPECT_NEAR(approach_cycles * rig.period, 0.8, 0.01);
  EXPECT_EQ(rig.loop.state().force->phase, ForcePhase::Track);
  for (int i = 0; i < 3000; ++i) rig.tick(vision);
  const RobotLoopState& s = rig.loop.state();
  EXPECT_NEAR(s.force->force, 2.0, 1e-3);
  EXPECT_NEAR(-(*s.reading.wrench)(1), 2.0, 1e-3) << "the sensor's fy presses back";
  EXPECT_NEAR(s.reading.world_T_probe.translation.y(), 0.002, 2e-6);
  EXPECT_DOUBLE_EQ(s.commanded(0), 0.002) << "vision's vx passes";
  EXPECT_NEAR(s.commanded(1), 0.0, 1e-5) << "vy is the force law's, not vision's 0.05";
  EXPECT_TRUE(s.force_fault.empty());
}

// A skin tilted 45 degrees about z (tissue towards +x and +y): vision's vx of 5 cm/s drives the face
// into it faster than the force loop's bounded vy (1 cm/s) can back off, the force passes max.
TEST(RobotLoop, ForceControlRetractsAboveMaxThenRests) {
  SimulatedRobotOptions o = ContactRig::robot();
  o.start_pose = Pose{};
  o.contact->normal = Eigen::Vector3d(-1, -1, 0).normalized();
  o.contact->point = Eigen::Vector3d(0.002, 0.002, 0) / std::sqrt(2.0);  // 2 mm from the probe origin
  RobotLoopSettings settings = ContactRig::settings();
  settings.force->max = 2.5;
  ContactRig rig(o, settings);
  for (int i = 0; i < 5000 && rig.tick(Twist::Zero()).force->phase == ForcePhase::Approach; ++i) {
  }
  ASSERT_EQ(rig.loop.state().force->phase, ForcePhase::Track);
  Twist push = Twist::Zero();
  push(0) = 0.05;
  for (int i = 0; i < 3000 && rig.loop.state().force->phase == ForcePhase::Track; ++i) rig.tick(push);
  ASSERT_EQ(rig.loop.state().force->phase, ForcePhase::Retract);
  EXPECT_NE(rig.loop.state().force_fault.find("above max"), std::string::npos) << rig.loop.state().force_fault;
  EXPECT_LT(rig.loop.state().commanded(1), 0.0) << "along -Y";
  EXPECT_EQ(rig.loop.state().commanded(0), 0.0) << "vision no longer moves the probe";
  for (int i = 0; i < 5000 && rig.loop.state().force->phase == ForcePhase::Retract; ++i) rig.tick(push);
  EXPECT_EQ(rig.loop.state().force->phase, ForcePhase::Rest);
  for (int i = 0; i < 30; ++i) rig.tick(push);
  EXPECT_TRUE(rig.loop.state().commanded.isZero(0.0));
  EXPECT_TRUE(rig.loop.state().reading.at_rest) << "at rest within 30 ms of the release";
}

// A stale command stream under force control: rest whatever the phase (not the force law), and
// tracking resumes with the stream.
TEST(RobotLoop, ForceControlStopsOnAStaleCommandAndResumes) {
  ContactRig rig;
  while (rig.tick(Twist::Zero()).force->phase == ForcePhase::Approach) {
  }
  for (int i = 0; i < 100; ++i) {
    rig.now += rig.period;
    rig.loop.cycle(rig.now, rig.period);
  }
  EXPECT_EQ(rig.loop.state().mode, RobotMode::WatchdogStop);
  EXPECT_TRUE(rig.loop.state().commanded.isZero(0.0));
  EXPECT_TRUE(rig.loop.state().reading.at_rest);
  EXPECT_EQ(rig.loop.state().force->phase, ForcePhase::Track);
  rig.tick(Twist::Zero());
  EXPECT_EQ(rig.loop.state().mode, RobotMode::Active);
}

TEST(RobotLoop, ForceControlNeedsAForceSensor) {
  RobotLoop loop(std::make_unique<SimulatedRobot>(SimulatedRobotOptions{}), ContactRig::settings());
  const hardware::Status s = loop.configure();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find("force/torque sensor"), std::string::npos) << s.error;
  RobotLoopSettings bad = ContactRig::settings();
  bad.force->gain = -1;
  EXPECT_THROW(loop.setForceControl(bad.force), std::invalid_argument);
}

// A NaN reading (a broken sensor) ends force control at rest, with the reason; a reading that
// goes missing faults the robot.
TEST(RobotLoop, ForceControlRestsOnANonFiniteOrMissingReading) {
  auto owned = std::make_unique<FlakyRobot>();
  FlakyRobot& robot = *owned;
  robot.sensor = true;
  robot.wrench = hardware::Wrench::Zero();
  RobotLoop loop(std::move(owned), ContactRig::settings());
  ASSERT_TRUE(loop.configure().ok());
  ASSERT_TRUE(loop.activate().ok());
  loop.submit(Twist::Zero(), 1.0);
  loop.cycle(1.0, 0.001);
  EXPECT_GT(robot.sent(1), 0.0) << "approaching";
  (*robot.wrench)(1) = std::nan("");
  loop.submit(Twist::Zero(), 1.001);
  const RobotLoopState& s = loop.cycle(1.001, 0.001);
  EXPECT_EQ(s.force->phase, ForcePhase::Rest);
  EXPECT_NE(s.force_fault.find("not finite"), std::string::npos) << s.force_fault;
  EXPECT_TRUE(robot.sent.isZero(0.0));
  robot.wrench.reset();
  loop.submit(Twist::Zero(), 1.002);
  EXPECT_EQ(loop.cycle(1.002, 0.001).mode, RobotMode::Fault);
  EXPECT_NE(loop.state().fault.find("no force/torque reading"), std::string::npos) << loop.state().fault;
}

// A lost contact (the body moved away, the probe slipped): the force loop rests in that period,
// nothing is written but rest (the safety budget is 100 ms; here it is one period).
TEST(RobotLoop, ForceControlRestsInThePeriodTheContactIsLost) {
  auto owned = std::make_unique<FlakyRobot>();
  FlakyRobot& robot = *owned;
  robot.sensor = true;
  robot.wrench = hardware::Wrench::Zero();
  (*robot.wrench)(1) = -2.0;  // pressing 2 N: tracking at once
  RobotLoop loop(std::move(owned), ContactRig::settings());
  ASSERT_TRUE(loop.configure().ok());
  ASSERT_TRUE(loop.activate().ok());
  Twist vision = Twist::Zero();
  vision(0) = 0.01;
  double t = 1.0;
  for (int i = 0; i < 10; ++i, t += 0.001) {
    loop.submit(vision, t);
    loop.cycle(t, 0.001);
  }
  ASSERT_EQ(loop.state().force->phase, ForcePhase::Track);
  EXPECT_DOUBLE_EQ(robot.sent(0), 0.01);
  (*robot.wrench)(1) = -0.05;
  loop.submit(vision, t);
  const RobotLoopState& s = loop.cycle(t, 0.001);
  EXPECT_EQ(s.force->phase, ForcePhase::Rest);
  EXPECT_NE(s.force_fault.find("contact lost"), std::string::npos) << s.force_fault;
  EXPECT_TRUE(robot.sent.isZero(0.0)) << "rest written in the same period";
  (*robot.wrench)(1) = -2.0;  // contact again: rest stays (a new approach needs a new activation)
  loop.submit(vision, t + 0.001);
  loop.cycle(t + 0.001, 0.001);
  EXPECT_TRUE(robot.sent.isZero(0.0));
}

// A force/torque stream that stalls (the driver keeps its last sample): once the sample is older
// than max_wrench_age (10 ms), force control ends at rest with the reason.
TEST(RobotLoop, ForceControlRestsOnAStaleReading) {
  auto owned = std::make_unique<FlakyRobot>();
  FlakyRobot& robot = *owned;
  robot.sensor = true;
  robot.wrench = hardware::Wrench::Zero();
  (*robot.wrench)(1) = -2.0;
  RobotLoop loop(std::move(owned), ContactRig::settings());
  ASSERT_TRUE(loop.configure().ok());
  ASSERT_TRUE(loop.activate().ok());
  Twist vision = Twist::Zero();
  vision(0) = 0.01;
  double t = 1.0;
  for (int i = 0; i < 5; ++i, t += 0.002) {
    loop.submit(vision, t);
    loop.cycle(t, 0.002);
  }
  ASSERT_EQ(loop.state().force->phase, ForcePhase::Track);
  robot.sensor_stalled = true;
  int moving = 0;
  for (int i = 0; i < 10; ++i, t += 0.002) {
    loop.submit(vision, t);
    if (!loop.cycle(t, 0.002).commanded.isZero(0.0)) ++moving;
  }
  // 10 ms of a stalled stream: 4 or 5 periods of 2 ms (the age reaches exactly 10 ms at the fifth,
  // where rounding decides), then rest.
  EXPECT_GE(moving, 4);
  EXPECT_LE(moving, 5);
  EXPECT_EQ(loop.state().force->phase, ForcePhase::Rest);
  EXPECT_NE(loop.state().force_fault.find("stale force reading"), std::string::npos) << loop.state().force_fault;
  EXPECT_TRUE(robot.sent.isZero(0.0));
}

TEST(RobotLoop, ForceControlRetractsWhenTheSensorSaturates) {
  SimulatedRobotOptions o = ContactRig::robot();
  o.contact->stiffness = 1e7;  // 2 mm of air, then a stiff body: the approach saturates the sensor
  o.force_sensor.force_range = 5.0;
  ContactRig rig(o);
  for (int i = 0; i < 2000 && rig.loop.state().force_fault.empty(); ++i) rig.tick(Twist::Zero());
  EXPECT_NE(rig.loop.state().force_fault.find("saturated"), std::string::npos) << rig.loop.state().force_fault;
}

TEST(RobotLoop, BadSettingsAndNullDriverAreRefused) {
  RobotLoopSettings s;
  s.command_timeout = 0;
  EXPECT_THROW(RobotLoop(std::make_unique<SimulatedRobot>(SimulatedRobotOptions{}), s), std::invalid_argument);
  EXPECT_THROW(RobotLoop(nullptr, {}), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::robot
