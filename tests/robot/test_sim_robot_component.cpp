// The sim_robot component in a container on each vendor, driven by a separate DDS participant:
// it follows a 500 Hz twist stream, its watchdog stops the probe when the stream stops, an inactive
// robot refuses motion, and NaN / stale / future-stamped commands are rejected.
#include "../perception/graph_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/robot/robot_driver_component.hpp"

#ifndef SONOSERVO_SCENARIOS_DIR
#error "SONOSERVO_SCENARIOS_DIR must name bringup/scenarios"
#endif

namespace sonoservo::test {
namespace {

using namespace std::chrono_literals;
namespace gm = geometry_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;
using robot::RobotDriverComponent;

gm::TwistStamped_ command(const Twist& twist, double stamp_offset_s = 0.0) {
  gm::TwistStamped_ c;
  c.header().stamp(graph::toTimeMsg(graph::WallClock::now() + std::chrono::duration_cast<graph::WallClock::duration>(
                                                                  std::chrono::duration<double>(stamp_offset_s))));
  c.header().frame_id("probe");
  c.twist(graph::toTwistMsg(twist));
  return c;
}

Twist twistOf(double vx, double wz) {
  Twist t = Twist::Zero();
  t(0) = vx;
  t(5) = wz;
  return t;
}

Pose poseOf(const gm::PoseStamped_& m) { return graph::fromPoseMsg(m.pose()); }

struct RobotRig {
  RobotRig(runtime::Vendor vendor, int domainIndex, const std::string& parameters)
      : container(containerOptions(vendor, graphTestDomain(domainIndex), "robot_rig")),
        robot(dynamic_cast<RobotDriverComponent&>(
            container.load({"sim_robot", "robot", YAML::Load(parameters), /*realtime=*/true, {}}))),
        peer(testTransport(vendor, graphTestDomain(domainIndex), "robot_peer")),
        poses(*peer, "rt/robot/probe_pose", runtime::qos::robotState()),
        states(*peer, "rt/robot/state", runtime::qos::robotState()),
        commands(*peer, "rt/robot/cmd_twist", runtime::qos::command(500.0)) {}

  bool connected() const {
    return commands.matchedReaders() >= 1 && poses.matchedWriters() >= 1 && states.matchedWriters() >= 1;
  }
  Pose lastPose() const { return poseOf(poses.entries().back().sample); }
  uint8_t lastMode() const { return states.entries().back().sample.mode(); }

  runtime::Container container;
  RobotDriverComponent& robot;
  std::unique_ptr<runtime::Transport> peer;
  Collector<gm::PoseStamped_> poses;
  Collector<so::RobotState_> states;
  PeriodicWriter<gm::TwistStamped_> commands;
};

class SimRobotComponent : public VendorTest {};

const Pose kStart = Pose::fromVector(std::array<double, 6>{0.01, -0.02, 0.03, 0.1, 0.2, -0.1});
const std::string kStartParameters = "{start_pose: [0.01, -0.02, 0.03, 0.1, 0.2, -0.1]}";

TEST_P(SimRobotComponent, SimRobotFollowsTheTwistAndItsWatchdogStopsIt) {
  RobotRig rig(GetParam(), 0, kStartParameters);
  rig.container.configureAll();
  rig.container.activateAll();
  ASSERT_TRUE(waitUntil([&] { return rig.connected() && rig.poses.size() > 10; }));
  EXPECT_LT(positionDistance(rig.lastPose(), kStart), 1e-12) << "moved without a command";

  const Twist twist = twistOf(0.02, 0.1);
  rig.commands.start(2000us, [&] { return command(twist); });
  std::this_thread::sleep_for(1000ms);
  const auto moving = rig.poses.entries();
  rig.commands.stop();
  const auto last_write = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(300ms);

  // Speed while the robot reports following the command at full speed (on a loaded machine the test's
  // writer thread can miss the 20 ms timeout now and then; the watchdog then rightly slows the probe).
  ASSERT_GT(moving.size(), 200u) << "robot/probe_pose should come at ~500 Hz";
  const auto states = rig.states.entries();
  std::size_t following = 0;
  for (const auto& st : states)
    if (st.sample.mode() == sonoservo_msgs::msg::RobotState_Constants::MODE_ACTIVE &&
        (graph::fromTwistMsg(st.sample.probe_twist()) - twist).norm() < 1e-12)
      ++following;
  double distance = 0, angle = 0, time = 0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    const auto& a = states[i - 1].sample;
    const auto& b = states[i].sample;
    const bool at_speed = [&](const so::RobotState_& st) {
      return (graph::fromTwistMsg(st.probe_twist()) - twist).norm() < 1e-12;
    }(a) && (graph::fromTwistMsg(b.probe_twist()) - twist).norm() < 1e-12;
    if (!at_speed) continue;
    distance += positionDistance(graph::fromPoseMsg(a.probe_pose()), graph::fromPoseMsg(b.probe_pose()));
    angle += rotationDistance(graph::fromPoseMsg(a.probe_pose()), graph::fromPoseMsg(b.probe_pose()));
    time += graph::secondsBetween(a.header().stamp(), b.header().stamp());
  }
  ASSERT_GT(time, 0.3) << "too little time at the commanded speed";
  const double speed = distance / time, turn = angle / time;
  EXPECT_NEAR(speed, 0.02, 0.001) << "over " << time << " s at speed";
  EXPECT_NEAR(turn, 0.1, 0.005);
  EXPECT_GT(following, states.size() / 2) << "states following the command";
  EXPECT_GT(rig.robot.commandsAccepted(), 0.8 * rig.commands.written());

  // Watchdog: the published pose stops changing within 100 ms of the last command.
  const auto after = rig.poses.entries();
  const Pose final_pose = poseOf(after.back().sample);
  auto last_change = after.front().arrival;
  for (std::size_t i = 1; i < after.size(); ++i)
    if (positionDistance(poseOf(after[i].sample), poseOf(after[i - 1].sample)) > 0 ||
        rotationDistance(poseOf(after[i].sample), poseOf(after[i - 1].sample)) > 0)
      last_change = after[i].arrival;
  const double stop_delay = std::chrono::duration<double>(last_change - last_write).count();
  std::printf("sim_robot: speed %.5f m/s, turn %.4f rad/s, pose at rest %.1f ms after the last command\n", speed, turn,
              stop_delay * 1e3);
  // Measured 21.0-21.7 ms (components/robot/README.md): timeout 20 ms + 2 ms deceleration, within a
  // 2 ms period. Bounds: not before the timeout (less the writer's last period), and with 38 ms of
  // margin for delivery under load (the budget is 100 ms).
  EXPECT_GT(stop_delay, 0.018) << "the watchdog stopped the probe before its timeout";
  EXPECT_LT(stop_delay, 0.060) << "pose still moving " << stop_delay * 1e3 << " ms after the last command";
  EXPECT_GT(positionDistance(final_pose, kStart), 0.01) << "did it move at all?";
  EXPECT_EQ(rig.lastMode(), sonoservo_msgs::msg::RobotState_Constants::MODE_WATCHDOG_STOP);
}

TEST_P(SimRobotComponent, InactiveSimRobotRefusesMotion) {
  RobotRig rig(GetParam(), 1, kStartParameters);
  rig.container.configureAll();  // inactive: state is published, commands wait in the mailbox
  ASSERT_TRUE(waitUntil([&] { return rig.connected() && rig.states.size() > 10; }));
  EXPECT_EQ(rig.lastMode(), sonoservo_msgs::msg::RobotState_Constants::MODE_INACTIVE);
  rig.commands.start(2000us, [&] { return command(twistOf(0.05, 0.0)); });
  std::this_thread::sleep_for(300ms);
  rig.commands.stop();
  EXPECT_LT(positionDistance(rig.lastPose(), kStart), 1e-12) << "an inactive robot moved";
  EXPECT_EQ(rig.robot.commandsAccepted(), 0u);
  std::this_thread::sleep_for(100ms);  // the command waiting in the mailbox is now stale
  rig.container.activateAll();
  std::this_thread::sleep_for(300ms);
  EXPECT_LT(positionDistance(rig.lastPose(), kStart), 1e-12) << "a command queued while inactive moved the robot";
  EXPECT_GE(rig.robot.staleCommands(), 1u);
  EXPECT_EQ(rig.lastMode(), sonoservo_msgs::msg::RobotState_Constants::MODE_ACTIVE);
}

TEST_P(SimRobotComponent, SimRobotRejectsNonFiniteAndStaleCommands) {
  RobotRig rig(GetParam(), 2, kStartParameters);
  rig.container.configureAll();
  rig.container.activateAll();
  ASSERT_TRUE(waitUntil([&] { return rig.connected() && rig.poses.size() > 10; }));
  rig.commands.start(2000us, [&] { return command(twistOf(std::nan(""), 0.0)); });
  std::this_thread::sleep_for(200ms);
  rig.commands.start(2000us, [&] { return command(twistOf(0.05, 0.0), -1.0); });  // stamped 1 s ago
  std::this_thread::sleep_for(200ms);
  rig.commands.start(2000us, [&] { return command(twistOf(0.05, 0.0), +1.0); });  // 1 s in the future
  std::this_thread::sleep_for(200ms);
  rig.commands.stop();
  std::this_thread::sleep_for(50ms);
  EXPECT_LT(positionDistance(rig.lastPose(), kStart), 1e-12) << "a rejected command moved the robot";
  EXPECT_GE(rig.robot.invalidCommands(), 20u);
  EXPECT_GE(rig.robot.staleCommands(), 40u);
  EXPECT_EQ(rig.robot.commandsAccepted(), 0u);
  // The same stream with good stamps does move it (the checks above can fail).
  rig.commands.start(2000us, [&] { return command(twistOf(0.05, 0.0)); });
  std::this_thread::sleep_for(200ms);
  rig.commands.stop();
  std::this_thread::sleep_for(100ms);
  EXPECT_GT(positionDistance(rig.lastPose(), kStart), 0.005);
}

// A scenario in contact (ellipsoid_contact_force.yaml: 2 mm above a 1000 N/m skin, 2 N desired,
// sensor noise 0.05 N): on a zero command stream the robot approaches, then its force loop holds
// 2 N; robot/wrench and robot/force_status say so; the stream stops: at rest within 100 ms.
TEST_P(SimRobotComponent, SimRobotInContactRunsTheForceLoop) {
  RobotRig rig(GetParam(), 0,
               "{state_rate: 1000.0, scenario: " SONOSERVO_SCENARIOS_DIR "/ellipsoid_contact_force.yaml}");
  Collector<gm::WrenchStamped_> wrenches(*rig.peer, "rt/robot/wrench", runtime::qos::robotState());
  Collector<so::ForceStatus_> force(*rig.peer, "rt/robot/force_status", runtime::qos::robotState());
  rig.container.configureAll();
  rig.container.activateAll();
  ASSERT_TRUE(waitUntil([&] { return rig.connected() && wrenches.size() > 10 && force.size() > 10; }));
  namespace c = sonoservo_msgs::msg::ForceStatus_Constants;
  EXPECT_EQ(force.entries().back().sample.phase(), c::PHASE_APPROACH) << "no approach before a command stream";
  rig.commands.start(2000us, [&] { return command(Twist::Zero()); });
  // 2 mm of air and 2 mm of tissue at 5 mm/s (damping slows the last part): ~0.9 s.
  ASSERT_TRUE(waitUntil([&] { return force.entries().back().sample.phase() == c::PHASE_TRACK; }, 5s))
      << "phase " << int(force.entries().back().sample.phase());
  std::this_thread::sleep_for(1500ms);
  const std::size_t from = wrenches.size();
  std::this_thread::sleep_for(500ms);
  const auto samples = wrenches.entries();
  double sum = 0, sum_squared = 0;
  for (std::size_t i = from; i < samples.size(); ++i) {
    const double f = -graph::fromWrenchMsg(samples[i].sample.wrench())(1);
    sum += f;
    sum_squared += (f - 2.0) * (f - 2.0);
  }
  const double n = static_cast<double>(samples.size() - from);
  ASSERT_GT(n, 200) << "robot/wrench should come at ~1 kHz";
  std::printf("sim_robot in contact: %.0f wrench samples in 0.5 s, mean %.4f N, rms error %.4f N\n", n, sum / n,
              std::sqrt(sum_squared / n));
  EXPECT_NEAR(sum / n, 2.0, 0.02);
  EXPECT_LT(std::sqrt(sum_squared / n), 0.1);
  const auto& status = force.entries().back().sample;
  EXPECT_EQ(status.axis(), 1);
  EXPECT_DOUBLE_EQ(status.desired(), 2.0);
  EXPECT_TRUE(status.fault().empty()) << status.fault();
  EXPECT_EQ(samples.back().sample.header().frame_id(), "probe");
  EXPECT_NEAR(-rig.states.entries().back().sample.wrench().force().y(), 2.0, 0.3) << "robot/state carries it too";
  rig.commands.stop();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(rig.lastMode(), sonoservo_msgs::msg::RobotState_Constants::MODE_WATCHDOG_STOP);
  const auto after = rig.poses.entries();
  ASSERT_GT(after.size(), 100u);
  const Pose last = poseOf(after.back().sample);
  for (std::size_t i = after.size() - 100; i < after.size(); ++i)
    EXPECT_EQ(positionDistance(poseOf(after[i].sample), last), 0.0) << "still moving 200 ms after the stream stopped";
}

// Contact lost: a skin tilted 45 degrees (tissue towards +x and +y); once the force loop tracks,
// the command moves the probe along -x at 5 cm/s, away from the skin faster than the force loop's
// bounded vy (1 cm/s) can follow. The force loop rests ("contact lost") and robot/state shows the
// probe at rest within 100 ms of the first robot/force_status that says so (stamps of one clock).
TEST_P(SimRobotComponent, SimRobotAtRestWithin100msOfALostContact) {
  const std::string scenario = testing::TempDir() + "/tilted_skin_" + vendorLabel(GetParam()) + ".yaml";
  {
    std::ifstream in(SONOSERVO_SCENARIOS_DIR "/ellipsoid_contact_force.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    yaml = yaml.substr(0, yaml.find("contact:"));
    yaml +=
        "contact:\n  plane: {point: [0.0014142136, 0.0014142136, 0], normal: [-1, -1, 0]}\n  stiffness: 1000\n"
        "force_sensor: {rate: 1000, force_noise: 0.05, seed: 3}\nforce: {axis: y, desired: 2.0, max: 6.0}\n";
    std::ofstream(scenario) << yaml;
  }
  RobotRig rig(GetParam(), 1, "{start_pose: [0, 0, 0, 0, 0, 0], scenario: '" + scenario + "'}");
  Collector<so::ForceStatus_> force(*rig.peer, "rt/robot/force_status", runtime::qos::robotState());
  rig.container.configureAll();
  rig.container.activateAll();
  ASSERT_TRUE(waitUntil([&] { return rig.connected() && force.size() > 10; }));
  namespace c = sonoservo_msgs::msg::ForceStatus_Constants;
  std::atomic<bool> away{false};
  rig.commands.start(2000us, [&] { return command(away ? twistOf(-0.05, 0) : Twist::Zero()); });
  ASSERT_TRUE(waitUntil([&] { return force.entries().back().sample.phase() == c::PHASE_TRACK; }, 5s));
  away = true;
  ASSERT_TRUE(waitUntil([&] { return force.entries().back().sample.phase() == c::PHASE_REST; }, 5s));
  std::this_thread::sleep_for(300ms);
  rig.commands.stop();
  double lost_at = NAN;
  for (const auto& e : force.entries())
    if (e.sample.phase() == c::PHASE_REST) {
      EXPECT_NE(e.sample.fault().find("contact lost"), std::string::npos) << e.sample.fault();
      lost_at = graph::stampNanoseconds(e.sample.header().stamp()) * 1e-9;
      break;
    }
  ASSERT_FALSE(std::isnan(lost_at));
  double rest_at = NAN;
  for (const auto& e : rig.states.entries()) {
    const double t = graph::stampNanoseconds(e.sample.header().stamp()) * 1e-9;
    if (t >= lost_at && graph::fromTwistMsg(e.sample.probe_twist()).isZero(0.0)) {
      rest_at = t;
      break;
    }
  }
  ASSERT_FALSE(std::isnan(rest_at)) << "never at rest after the contact was lost";
  std::printf("sim_robot: at rest %.1f ms after the force loop reported the lost contact\n", (rest_at - lost_at) * 1e3);
  // Measured 5.8 ms (5 ms of deceleration from 5 cm/s, one period): both stamps are the robot's own
  // cycles, so delivery does not enter; 20 ms leaves room for late cycles on a loaded machine.
  EXPECT_LT(rest_at - lost_at, 0.02);
  EXPECT_EQ(rig.lastMode(), sonoservo_msgs::msg::RobotState_Constants::MODE_ACTIVE) << "not a driver fault";
}

TEST_P(SimRobotComponent, SimRobotParameters) {
  {
    RobotRig rig(GetParam(), 3, "{scenario: " SONOSERVO_SCENARIOS_DIR "/ellipsoid_model_l1.yaml}");
    rig.container.configureAll();
    ASSERT_TRUE(waitUntil([&] { return rig.poses.size() > 2; }));
    const Pose expected = Pose::fromVector(std::array<double, 6>{0.006, -0.004, 0.012, 0.25, -0.45, 0.35});
    EXPECT_LT(positionDistance(rig.lastPose(), expected), 1e-9) << "start pose not the scenario's";
    EXPECT_LT(rotationDistance(rig.lastPose(), expected), 1e-9);
  }
  runtime::Container container(containerOptions(GetParam(), graphTestDomain(3), "robot_params"));
  auto expectError = [&](const std::string& parameters, const std::string& name) {
    try {
      container.load({"sim_robot", "bad", YAML::Load(parameters), false, {}});
      ADD_FAILURE() << parameters << " accepted";
    } catch (const runtime::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expectError("{max_linear_velocity: -1}", "max_linear_velocity");
  expectError("{start_pose: [0, 0, 0, 0, 0]}", "start_pose");
  expectError("{flange_T_probe: [0, 0, 0.1]}", "flange_T_probe");
  {  // the scenario is read at configure
    runtime::Container scenario_container(containerOptions(GetParam(), graphTestDomain(3), "robot_scenario"));
    scenario_container.load({"sim_robot", "no_scenario", YAML::Load("{scenario: /no/such/file.yaml}"), false, {}});
    try {
      scenario_container.configureAll();
      ADD_FAILURE() << "a missing scenario was accepted";
    } catch (const runtime::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("parameter 'scenario'"), std::string::npos) << e.what();
    }
  }
  expectError("{command_timeout: 0}", "command_timeout");
}

INSTANTIATE_TEST_SUITE_P(Vendors, SimRobotComponent,
                         ::testing::Values(runtime::Vendor::FastDds, runtime::Vendor::CycloneDds), vendorParamName);

}  // namespace
}  // namespace sonoservo::test
