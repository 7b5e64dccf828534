// The simulated robot (DDS-free) behind the RobotDriver interface: exact integration of a constant
// twist, whole internal steps, velocity and acceleration limits, the hand-eye transform, the
// lifecycle (only an active robot moves; deactivate and errors bring it to rest), on loop time.
#include "sonoservo/hardware/simulated/simulated_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sonoservo::hardware::simulated {
namespace {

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
  return o;
}

/// An active robot whose clock starts at `t0`, as the robot loop drives it.
struct Rig {
  explicit Rig(const SimulatedRobotOptions& o, double t0 = 100.0) : robot(o), now(t0) {
    EXPECT_TRUE(robot.configure().ok());
    EXPECT_TRUE(robot.activate().ok());
    EXPECT_TRUE(robot.read(now, 0.0).ok());
  }
  /// read at now; then send `command` (when given)
  const RobotReading& cycle(std::optional<Twist> command = std::nullopt) {
    EXPECT_TRUE(robot.read(now, 0.002).ok());
    if (command) {
      EXPECT_TRUE(robot.setCommand(*command));
      EXPECT_TRUE(robot.write(now, 0.002).ok());
    }
    return robot.reading();
  }
  SimulatedRobot robot;
  double now;
};

TEST(SimulatedRobot, ConstantTwistIntegratesAsTheExponentialMap) {
  Rig rig(fastOptions());
  const Twist xi = twistOf(0.02, -0.01, 0.015, 0.3, -0.2, 0.5);
  rig.cycle(xi);
  rig.now += 0.5;
  const RobotReading& r = rig.cycle();
  const Pose expected = applyBodyTwist(fastOptions().start_pose, xi, 0.5);
  EXPECT_LT(positionDistance(r.world_T_probe, expected), 1e-12);
  EXPECT_LT(rotationDistance(r.world_T_probe, expected), 1e-12);
  EXPECT_TRUE(r.twist.isApprox(xi, 1e-12));
  EXPECT_EQ(r.time, rig.now);
  EXPECT_FALSE(r.wrench) << "no force sensor on the simulated robot yet";
}

// With a hand-eye transform the flange moves, and the probe still follows exp(xi t) in its frame.
TEST(SimulatedRobot, ProbeTwistIsExactThroughTheHandEyeTransform) {
  SimulatedRobotOptions o = fastOptions();
  o.flange_T_probe = Pose::fromVector(std::array<double, 6>{0.02, -0.01, 0.15, 0.3, -0.4, 1.2});
  Rig rig(o);
  const Twist xi = twistOf(0.02, -0.01, 0.015, 0.3, -0.2, 0.5);
  rig.cycle(xi);
  rig.now += 0.5;
  const RobotReading& r = rig.cycle();
  const Pose expected = applyBodyTwist(o.start_pose, xi, 0.5);
  EXPECT_LT(positionDistance(r.world_T_probe, expected), 1e-12);
  EXPECT_LT(rotationDistance(r.world_T_probe, expected), 1e-12);
  EXPECT_EQ(rig.robot.description().flange_T_probe.toVector(), o.flange_T_probe.toVector());
}

TEST(SimulatedRobot, AdvancesInWholeSteps) {
  Rig rig(fastOptions());
  const Twist xi = twistOf(0.1, 0, 0, 0, 0, 0);
  rig.cycle(xi);
  rig.now += 0.0105;  // 10 whole steps of 1 ms
  const RobotReading& r = rig.cycle();
  const Pose expected = applyBodyTwist(fastOptions().start_pose, xi, 0.010);
  EXPECT_LT(positionDistance(r.world_T_probe, expected), 1e-12);
}

TEST(SimulatedRobot, VelocityIsClampedToItsLimits) {
  SimulatedRobotOptions o = fastOptions();
  o.max_linear_velocity = 0.05;
  o.max_angular_velocity = 0.4;
  Rig rig(o);
  rig.cycle(twistOf(0.3, 0.4, 0, 0, 0, 3.0));  // |v| = 0.5, |w| = 3
  rig.now += 0.01;
  const RobotReading& r = rig.cycle();
  EXPECT_NEAR(r.twist.head<3>().norm(), 0.05, 1e-12);
  EXPECT_NEAR(r.twist.tail<3>().norm(), 0.4, 1e-12);
  EXPECT_NEAR(r.twist(0) / r.twist(1), 0.75, 1e-12) << "clamping must keep the direction";
}

TEST(SimulatedRobot, AccelerationLimitShapesTheRamp) {
  SimulatedRobotOptions o = fastOptions();
  o.max_linear_acceleration = 2.0;  // 0.1 m/s reached after 50 ms
  Rig rig(o);
  rig.cycle(twistOf(0.1, 0, 0, 0, 0, 0));
  rig.now += 0.020;
  EXPECT_NEAR(rig.cycle().twist(0), 0.040, 1e-12);
  rig.now += 0.040;
  const RobotReading& r = rig.cycle();
  EXPECT_NEAR(r.twist(0), 0.1, 1e-12);
  // Distance of the ramp: sum over 50 steps of k * 2e-3 * 1e-3 plus 10 steps at 0.1 m/s.
  const double ramp = 2.0 * 1e-6 * 50 * 51 / 2.0;
  const Eigen::Vector3d moved = fastOptions().start_pose.inverseTransform(r.world_T_probe.translation);
  EXPECT_NEAR(moved.x(), ramp + 10 * 0.1e-3, 1e-12);
}

// Deactivation sends the robot to rest at its deceleration limits: 0.2 m/s at 10 m/s^2 = 20 ms.
TEST(SimulatedRobot, DeactivatedRobotDeceleratesToRestAndRefusesMotion) {
  SimulatedRobotOptions o;  // defaults: 0.2 m/s, 10 m/s^2
  Rig rig(o);
  rig.cycle(twistOf(o.max_linear_velocity, 0, 0, 0, 0, 0));
  rig.now += 0.1;
  ASSERT_NEAR(rig.cycle().twist(0), o.max_linear_velocity, 1e-12);
  const double stop_from = rig.now;
  ASSERT_TRUE(rig.robot.deactivate().ok());
  rig.cycle(twistOf(0.1, 0, 0, 0, 0, 0));  // written while inactive: rest, not motion
  rig.now += 0.019;
  EXPECT_FALSE(rig.cycle().at_rest) << "decelerates, does not jump to rest";
  rig.now += 0.003;
  EXPECT_TRUE(rig.cycle().at_rest);
  // 20 steps of 0.01 m/s, or 21 when rounding leaves a residual below one step's change.
  EXPECT_NEAR(rig.robot.lastStopTime() - stop_from, 0.0205, 0.0006);
  rig.now += 0.1;
  const Pose rest = rig.cycle().world_T_probe;
  rig.now += 0.1;
  EXPECT_EQ(positionDistance(rig.cycle().world_T_probe, rest), 0.0);
}

TEST(SimulatedRobot, ActivationForgetsTheCommandFromBefore) {
  Rig rig(fastOptions());
  rig.cycle(twistOf(0.01, 0, 0, 0, 0, 0));
  ASSERT_TRUE(rig.robot.deactivate().ok());
  ASSERT_TRUE(rig.robot.activate().ok());
  EXPECT_TRUE(rig.robot.command().isZero(0.0));
  rig.robot.write(rig.now, 0.002);
  rig.now += 0.1;
  EXPECT_TRUE(rig.cycle().at_rest);
}

TEST(SimulatedRobot, ErrorBringsItToRestAndNeedsConfigure) {
  Rig rig(fastOptions());
  rig.cycle(twistOf(0.01, 0, 0, 0, 0, 0));
  rig.now += 0.01;
  ASSERT_FALSE(rig.cycle().at_rest);
  rig.robot.fail("injected");
  EXPECT_EQ(rig.robot.deviceState(), DeviceState::Unconfigured);
  EXPECT_EQ(rig.robot.lastError(), "injected");
  EXPECT_FALSE(rig.robot.activate().ok()) << "an errored device must be configured again";
  rig.now += 0.1;
  EXPECT_TRUE(rig.cycle().at_rest);
  ASSERT_TRUE(rig.robot.configure().ok());
  EXPECT_LT(positionDistance(rig.robot.reading().world_T_probe, fastOptions().start_pose), 1e-15)
      << "configure puts the simulated probe back at its start pose";
}

TEST(SimulatedRobot, NonFiniteCommandsAndTimesAreRefused) {
  Rig rig(fastOptions());
  EXPECT_FALSE(rig.robot.setCommand(twistOf(std::nan(""), 0, 0, 0, 0, 0)));
  EXPECT_FALSE(rig.robot.setCommand(twistOf(0, 0, 0, 0, INFINITY, 0)));
  EXPECT_TRUE(rig.robot.command().isZero(0.0)) << "a refused command leaves the old one";
  EXPECT_FALSE(rig.robot.read(NAN, 0.002).ok());
  EXPECT_FALSE(rig.robot.write(INFINITY, 0.002).ok());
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
  o = {};
  o.flange_T_probe.rotation(0, 0) = 2.0;
  EXPECT_THROW(SimulatedRobot{o}, std::invalid_argument);
}

// With a body to touch, every read carries the force sensor's sample of the contact: a probe
// pushed along its Y into a skin it faces reads k x depth back along -Y once it is in.
TEST(SimulatedRobot, ReadsTheForceSensorInContact) {
  SimulatedRobotOptions o = fastOptions();
  o.start_pose = Pose::fromVector(std::array<double, 6>{0.0, -0.001, 0.0, 0.0, 0.0, 0.0});  // 1 mm above
  config::ContactSettings skin;                                                             // y = 0, body at y > 0
  skin.stiffness = 1000.0;
  o.contact = skin;
  o.force_sensor.force_noise = o.force_sensor.torque_noise = 0.0;
  Rig rig(o);
  EXPECT_TRUE(rig.robot.description().has_force_sensor);
  ASSERT_TRUE(rig.cycle().wrench.has_value());
  EXPECT_EQ(*rig.robot.reading().wrench, Wrench::Zero());  // not touching yet
  rig.cycle(twistOf(0, 0.01, 0, 0, 0, 0));                 // 10 mm/s into the body
  rig.now += 0.3;                                          // 3 mm: 2 mm in
  const RobotReading& r = rig.cycle();
  const double depth = r.world_T_probe.translation.y();
  EXPECT_NEAR(depth, 0.002, 1e-9);
  EXPECT_NEAR((*r.wrench)[1], -1000.0 * depth, 1e-9);
  EXPECT_NEAR(r.wrench->head<3>().norm(), 1000.0 * depth, 1e-9);
  // Without a body: no sensor, no reading.
  SimulatedRobot free(fastOptions());
  EXPECT_FALSE(free.description().has_force_sensor);
  EXPECT_FALSE(free.reading().wrench.has_value());
  // A bad body is refused by name.
  o.contact->stiffness = -1.0;
  try {
    SimulatedRobot robot(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact.stiffness"), std::string::npos);
  }
}

// A hand-eye error (METHOD 5.5 / the thesis's X-experiments): the driver moves the flange through
// its estimate and reports the believed probe, which follows exp(xi t) exactly; the true probe
// follows the same flange motion through the true transform: exp(Ad(true^-1 est) xi t).
TEST(SimulatedRobot, HandEyeErrorMovesTheTrueProbeDifferently) {
  SimulatedRobotOptions o = fastOptions();
  o.flange_T_probe = Pose::fromVector(std::array<double, 6>{0.0, 0.0, 0.15, 0.0, 0.0, 0.0});
  const Pose error = Pose::fromVector(std::array<double, 6>{0.005, 0.0, 0.0, 0.0, 0.0, 3.0 * M_PI / 180});
  o.flange_T_probe_estimate = o.flange_T_probe * error;
  Rig rig(o);
  const Pose true_start = rig.robot.truePose();
  EXPECT_LT(positionDistance(true_start, o.start_pose), 1e-15) << "start_pose is where the probe really is";
  const Pose believed_start = rig.robot.reading().world_T_probe;
  EXPECT_LT(positionDistance(believed_start, o.start_pose * error), 1e-12);
  EXPECT_EQ(rig.robot.description().flange_T_probe.toVector(), o.flange_T_probe_estimate->toVector());
  const Twist xi = twistOf(0.0, 0.0, 0.0, 0.0, 0.0, 0.5);  // about the believed probe's z
  rig.cycle(xi);
  rig.now += 0.5;
  const RobotReading& r = rig.cycle();
  const Pose believed = applyBodyTwist(believed_start, xi, 0.5);
  EXPECT_LT(positionDistance(r.world_T_probe, believed), 1e-12);
  EXPECT_LT(rotationDistance(r.world_T_probe, believed), 1e-12);
  const Pose truth = applyBodyTwist(true_start, transformBodyTwist(error, xi), 0.5);
  EXPECT_LT(positionDistance(rig.robot.truePose(), truth), 1e-12);
  EXPECT_LT(rotationDistance(rig.robot.truePose(), truth), 1e-12);
  // 5 mm off the rotation axis: the true probe moves by 2 * 5 mm * sin(0.25 / 2) ~ 1.25 mm.
  EXPECT_NEAR(positionDistance(rig.robot.truePose(), true_start), 2 * 0.005 * std::sin(0.125), 1e-9);
  o.flange_T_probe_estimate->translation.x() = std::nan("");
  EXPECT_THROW(SimulatedRobot{o}, std::invalid_argument);
}

// A scenario read at configure time replaces the body, sensor and hand-eye transforms.
TEST(SimulatedRobot, SetWorldTakesEffectAtConfigure) {
  SimulatedRobot robot(fastOptions());
  ASSERT_FALSE(robot.description().has_force_sensor);
  config::ContactSettings skin;
  robot.setWorld(skin, config::ForceSensorSettings{}, Pose{}, std::nullopt);
  EXPECT_TRUE(robot.description().has_force_sensor);
  ASSERT_TRUE(robot.configure().ok());
  ASSERT_TRUE(robot.read(1.0, 0.0).ok());
  EXPECT_TRUE(robot.reading().wrench.has_value());
  skin.stiffness = 0.0;
  EXPECT_THROW(robot.setWorld(skin, config::ForceSensorSettings{}, Pose{}, std::nullopt), std::invalid_argument);
  EXPECT_TRUE(robot.description().has_force_sensor) << "a refused world leaves the robot as it was";
}

}  // namespace
}  // namespace sonoservo::hardware::simulated
