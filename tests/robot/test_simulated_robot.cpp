// The simulated robot (DDS-free): exact integration of a constant twist, velocity and acceleration
// limits, the command watchdog and the disabled state, on a manual clock.
#include "sonoservo/hardware/simulated_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sonoservo::hardware {
namespace {

struct ManualClock {
  double now = 100.0;
  SimulatedRobot::Clock clock() { return [this] { return now; }; }
};

Twist twistOf(double vx, double vy, double vz, double wx, double wy, double wz) {
  Twist t;
  t << vx, vy, vz, wx, wy, wz;
  return t;
}

SimulatedRobotOptions fastOptions() {
  SimulatedRobotOptions o;
  o.start_pose = Pose::fromVector(std::array<double, 6>{0.01, -0.02, 0.03, 0.1, -0.2, 0.3});
  o.max_linear_acceleration = 1e6;  // reached within the first step: isolates the integration
  o.max_angular_acceleration = 1e6;
  o.command_timeout = 10.0;
  return o;
}

TEST(SimulatedRobot, ConstantTwistIntegratesAsTheExponentialMap) {
  ManualClock clock;
  SimulatedRobot robot(fastOptions(), clock.clock());
  robot.enable();
  const Twist xi = twistOf(0.02, -0.01, 0.015, 0.3, -0.2, 0.5);
  ASSERT_TRUE(robot.writeCommand(xi));
  clock.now += 0.5;
  const RobotState state = robot.read();
  const Pose expected = applyBodyTwist(fastOptions().start_pose, xi, 0.5);
  EXPECT_LT(positionDistance(state.world_T_probe, expected), 1e-12);
  EXPECT_LT(rotationDistance(state.world_T_probe, expected), 1e-12);
  EXPECT_TRUE(state.twist.isApprox(xi, 1e-12));
  EXPECT_EQ(state.mode, RobotMode::Active);
}

TEST(SimulatedRobot, AdvancesInWholeSteps) {
  ManualClock clock;
  SimulatedRobot robot(fastOptions(), clock.clock());
  robot.enable();
  const Twist xi = twistOf(0.1, 0, 0, 0, 0, 0);
  robot.writeCommand(xi);
  clock.now += 0.0105;  // 10 whole steps of 1 ms
  const double x0 = fastOptions().start_pose.translation.x();
  const RobotState state = robot.read();
  const Pose expected = applyBodyTwist(fastOptions().start_pose, xi, 0.010);
  EXPECT_LT(positionDistance(state.world_T_probe, expected), 1e-12) << state.world_T_probe.translation.x() - x0;
}

TEST(SimulatedRobot, VelocityIsClampedToItsLimits) {
  ManualClock clock;
  SimulatedRobotOptions o = fastOptions();
  o.max_linear_velocity = 0.05;
  o.max_angular_velocity = 0.4;
  SimulatedRobot robot(o, clock.clock());
  robot.enable();
  robot.writeCommand(twistOf(0.3, 0.4, 0, 0, 0, 3.0));  // |v| = 0.5, |w| = 3
  clock.now += 0.01;
  const RobotState state = robot.read();
  EXPECT_NEAR(state.twist.head<3>().norm(), 0.05, 1e-12);
  EXPECT_NEAR(state.twist.tail<3>().norm(), 0.4, 1e-12);
  EXPECT_NEAR(state.twist(0) / state.twist(1), 0.75, 1e-12) << "clamping must keep the direction";
}

TEST(SimulatedRobot, AccelerationLimitShapesTheRamp) {
  ManualClock clock;
  SimulatedRobotOptions o = fastOptions();
  o.max_linear_acceleration = 2.0;  // 0.1 m/s reached after 50 ms
  SimulatedRobot robot(o, clock.clock());
  robot.enable();
  robot.writeCommand(twistOf(0.1, 0, 0, 0, 0, 0));
  clock.now += 0.020;
  EXPECT_NEAR(robot.read().twist(0), 0.040, 1e-12);
  clock.now += 0.040;
  const RobotState state = robot.read();
  EXPECT_NEAR(state.twist(0), 0.1, 1e-12);
  // Distance of the ramp: sum over 50 steps of k * 2e-3 * 1e-3 plus 10 steps at 0.1 m/s.
  const double ramp = 2.0 * 1e-6 * 50 * 51 / 2.0;
  const Eigen::Vector3d moved = fastOptions().start_pose.inverseTransform(state.world_T_probe.translation);
  EXPECT_NEAR(moved.x(), ramp + 10 * 0.1e-3, 1e-12);
}

TEST(SimulatedRobot, WatchdogBringsTheProbeToRestWithinTheBudget) {
  ManualClock clock;
  SimulatedRobotOptions o;  // defaults: 20 ms timeout, 10 m/s^2, 100 rad/s^2
  SimulatedRobot robot(o, clock.clock());
  robot.enable();
  const Twist fastest = twistOf(o.max_linear_velocity, 0, 0, 0, 0, o.max_angular_velocity);
  double last_command = 0;
  for (int i = 0; i < 100; ++i) {  // 500 Hz for 0.2 s: full speed
    robot.writeCommand(fastest);
    last_command = clock.now;
    clock.now += 0.002;
  }
  ASSERT_TRUE(robot.read().twist.isApprox(fastest, 1e-12));
  // Commands stop. Track the pose 1 ms at a time until it stops changing.
  Pose previous = robot.read().world_T_probe;
  double stopped_at = NAN;
  for (int ms = 0; ms < 200; ++ms) {
    clock.now += 0.001;
    const RobotState s = robot.read();
    if (positionDistance(s.world_T_probe, previous) == 0 && rotationDistance(s.world_T_probe, previous) == 0) {
      if (std::isnan(stopped_at)) stopped_at = clock.now;
    } else {
      stopped_at = NAN;
    }
    previous = s.world_T_probe;
  }
  ASSERT_FALSE(std::isnan(stopped_at)) << "never came to rest";
  const double stop_delay = stopped_at - last_command;
  EXPECT_LT(stop_delay, 0.070) << "timeout 20 ms + 20 ms deceleration (+ steps)";
  EXPECT_GT(stop_delay, o.command_timeout) << "stopped before the timeout";
  const RobotState s = robot.read();
  EXPECT_EQ(s.mode, RobotMode::WatchdogStop);
  EXPECT_TRUE(s.at_rest);
}

TEST(SimulatedRobot, FreshCommandAfterAWatchdogStopResumes) {
  ManualClock clock;
  SimulatedRobot robot(fastOptions(), clock.clock());
  SimulatedRobotOptions o = fastOptions();
  robot.enable();
  robot.writeCommand(twistOf(0.01, 0, 0, 0, 0, 0));
  clock.now += o.command_timeout + 0.1;
  EXPECT_EQ(robot.read().mode, RobotMode::WatchdogStop);
  robot.writeCommand(twistOf(0.01, 0, 0, 0, 0, 0));
  clock.now += 0.005;
  EXPECT_EQ(robot.read().mode, RobotMode::Active);
  EXPECT_NEAR(robot.read().twist(0), 0.01, 1e-12);
}

TEST(SimulatedRobot, DisabledRobotRefusesMotionAndNonFiniteCommandsAreRefused) {
  ManualClock clock;
  SimulatedRobot robot(fastOptions(), clock.clock());
  EXPECT_FALSE(robot.writeCommand(twistOf(0.01, 0, 0, 0, 0, 0))) << "accepted before enable";
  clock.now += 0.1;
  RobotState s = robot.read();
  EXPECT_EQ(s.mode, RobotMode::Disabled);
  EXPECT_LT(positionDistance(s.world_T_probe, fastOptions().start_pose), 1e-15);
  robot.enable();
  EXPECT_FALSE(robot.writeCommand(twistOf(std::nan(""), 0, 0, 0, 0, 0)));
  EXPECT_FALSE(robot.writeCommand(twistOf(0, 0, 0, 0, INFINITY, 0)));
  ASSERT_TRUE(robot.writeCommand(twistOf(0.01, 0, 0, 0, 0, 0)));
  clock.now += 0.1;
  EXPECT_FALSE(robot.read().at_rest);
  robot.disable();
  EXPECT_FALSE(robot.writeCommand(twistOf(0.01, 0, 0, 0, 0, 0)));
  clock.now += 0.1;
  s = robot.read();
  EXPECT_TRUE(s.at_rest) << "disable must bring the probe to rest";
  EXPECT_EQ(s.mode, RobotMode::Disabled);
}

TEST(SimulatedRobot, BadOptionsNameTheProblem) {
  SimulatedRobotOptions o;
  o.max_linear_acceleration = 0;
  try {
    SimulatedRobot robot(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_linear_acceleration"), std::string::npos);
  }
  o = {};
  o.start_pose.translation.x() = NAN;
  EXPECT_THROW(SimulatedRobot{o}, std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::hardware
