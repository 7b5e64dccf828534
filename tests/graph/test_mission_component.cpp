// The mission component reads its scenario and captures the targets' s* when configured, not when
// loaded: a bad scenario is a ParameterError of configure naming the parameter, and nothing is
// reported before configure.
#include "graph_test_support.hpp"
#include "../perception/graph_test_support.hpp"

#include <sonoservo/runtime/container.hpp>

#include <gtest/gtest.h>

#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/launch/mission_component.hpp"

namespace sonoservo::launch {
namespace {

runtime::ContainerOptions missionContainer(const std::string& name) {
  runtime::TransportOptions transport;
  transport.vendor = runtime::Vendor::CycloneDds;
  transport.domain = graph_test::graphDomain(17);
  return {name, transport};
}

TEST(MissionComponent, ReadsItsScenarioWhenConfigured) {
  runtime::Container bad(missionContainer("mission_bad"));
  auto& unconfigured = dynamic_cast<MissionComponent&>(
      bad.load({"mission", "mission", YAML::Load("{scenario: /no/such/scenario.yaml, capture: scenario}"), false, {}}));
  EXPECT_EQ(unconfigured.state(), runtime::LifecycleState::Unconfigured) << "loading must not read the scenario";
  EXPECT_EQ(unconfigured.outcome(), MissionAction::None);
  EXPECT_FALSE(unconfigured.robotAtRest(0.1));
  EXPECT_THROW(unconfigured.result(), std::logic_error);
  try {
    bad.configureAll();
    ADD_FAILURE() << "configured with a missing scenario";
  } catch (const runtime::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'scenario'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(unconfigured.state(), runtime::LifecycleState::Unconfigured);

  runtime::Container good(missionContainer("mission_good"));
  auto& mission = dynamic_cast<MissionComponent&>(
      good.load({"mission",
                 "mission",
                 YAML::Load("{scenario: " SONOSERVO_SCENARIO_DIR "/ellipsoid_model_l1.yaml, capture: scenario}"),
                 false,
                 {}}));
  good.configureAll();
  EXPECT_EQ(mission.state(), runtime::LifecycleState::Inactive);
  EXPECT_NO_THROW(mission.result());
  EXPECT_EQ(mission.outcome(), MissionAction::None);
  good.shutdownAll();
}

// Under force control the servo starts in contact: the mission sends no target while the robot's
// force loop approaches, sends the first once it tracks, and ends the run (Failed, the reason in
// the target's fault) when the force loop gives up.
TEST(MissionComponent, WaitsForContactAndStopsOnAForceFault) {
  namespace so = sonoservo_msgs::msg::dds_;
  namespace c = sonoservo_msgs::msg::ForceStatus_Constants;
  runtime::Container container(missionContainer("mission_contact"));
  auto& mission = dynamic_cast<MissionComponent&>(container.load(
      {"mission",
       "mission",
       YAML::Load("{scenario: " SONOSERVO_SCENARIO_DIR "/ellipsoid_contact_force.yaml, capture: scenario}"),
       false,
       {}}));
  auto peer = test::testTransport(runtime::Vendor::CycloneDds, graph_test::graphDomain(17), "force_peer");
  test::Collector<so::ServoTarget_> targets(*peer, "rt/servo/target", runtime::qos::latched());
  auto status =
      peer->createWriter("rt/robot/force_status", runtime::messageType<so::ForceStatus_>(), runtime::qos::robotState());
  container.configureAll();
  container.activateAll();
  auto send = [&](std::uint8_t phase, const std::string& fault) {
    so::ForceStatus_ m;
    m.header().stamp(graph::nowMsg());
    m.phase(phase);
    m.axis(1);
    m.force(phase == c::PHASE_TRACK ? 2.0 : 0.0);
    m.desired(2.0);
    m.fault(fault);
    status->write(&m);
  };
  ASSERT_TRUE(test::waitUntil([&] { return status->matchedReaders() >= 1 && targets.matchedWriters() >= 1; }));
  for (int i = 0; i < 10; ++i) {
    send(c::PHASE_APPROACH, "");
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  EXPECT_EQ(targets.size(), 0u) << "a target before contact";
  ASSERT_TRUE(test::waitUntil([&] {
    send(c::PHASE_TRACK, "");
    return targets.size() > 0;
  }));
  EXPECT_EQ(targets.entries().back().sample.target_id(), 0u);
  EXPECT_EQ(mission.outcome(), MissionAction::None);
  ASSERT_TRUE(test::waitUntil([&] {
    send(c::PHASE_REST, "contact lost (force 0.100 N < 0.200 N)");
    return mission.outcome() != MissionAction::None;
  }));
  EXPECT_EQ(mission.outcome(), MissionAction::Failed);
  const results::RunResult r = mission.result();
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_FALSE(r.targets[0].converged);
  EXPECT_NE(r.targets[0].fault.find("force loop: contact lost"), std::string::npos) << r.targets[0].fault;
  ASSERT_TRUE(r.force.has_value());
  EXPECT_DOUBLE_EQ(r.force->desired, 2.0);
  container.shutdownAll();
}

}  // namespace
}  // namespace sonoservo::launch
