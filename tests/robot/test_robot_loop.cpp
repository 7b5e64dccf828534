// The robot loop (DDS-free): read -> shape -> write over a RobotDriver. The watchdog brings the
// probe to rest within its budget when commands stop, a fresh command resumes, an inactive robot
// refuses motion, and a driver that fails faults the loop and stays at rest until configured.
#include "sonoservo/robot/robot_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  int errors = 0;
  hardware::Status read(double time, double) override {
    if (fail_read) return hardware::Status::failure("connection lost");
    reading_.time = time;
    return {};
  }
  const hardware::RobotReading& reading() const override { return reading_; }
  hardware::Status write(double, double) override {
    if (fail_write) return hardware::Status::failure("command rejected by the controller");
    sent = command();
    return {};
  }
  hardware::RobotDescription description() const override { return {}; }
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

TEST(RobotLoop, BadSettingsAndNullDriverAreRefused) {
  RobotLoopSettings s;
  s.command_timeout = 0;
  EXPECT_THROW(RobotLoop(std::make_unique<SimulatedRobot>(SimulatedRobotOptions{}), s), std::invalid_argument);
  EXPECT_THROW(RobotLoop(nullptr, {}), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::robot
