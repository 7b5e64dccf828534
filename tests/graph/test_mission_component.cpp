// The mission component reads its scenario and captures the targets' s* when configured, not when
// loaded: a bad scenario is a ParameterError of configure naming the parameter, and nothing is
// reported before configure.
#include "graph_test_support.hpp"

#include <sonoservo/runtime/container.hpp>

#include <gtest/gtest.h>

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

// Contact and force control run in `sonoservo sim` only: the graph refuses them by name rather than
// run a servo whose force axis nothing drives.
TEST(MissionComponent, RefusesAScenarioInContact) {
  runtime::Container c(missionContainer("mission_contact"));
  c.load({"mission",
          "mission",
          YAML::Load("{scenario: " SONOSERVO_SCENARIO_DIR "/ellipsoid_contact_force.yaml, capture: scenario}"),
          false,
          {}});
  try {
    c.configureAll();
    ADD_FAILURE() << "configured with a contact scenario";
  } catch (const runtime::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("not yet in the graph"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sonoservo::launch
