// Six-feature model-free servoing on asymmetric unions (issue #3, thesis 5.4 / C.3): after the
// thesis's open loop the probe must recover the target pose, not only the image, to the
// floating-point floor: measured 2.3e-13 / 1.4e-13 / 1.9e-12 m and 6.1e-12 / 5.2e-12 / 1.1e-10 rad
// (tilted lobe curved / straight, two lobes), bounds 3x the worst. The runs go through runScenario
// with the shipped scenario files, as `sonoservo sim` (tests/scenarios asserts each one's figures).
#include <gtest/gtest.h>

#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
// The scenario types live in the configuration library.
using config::loadScenarioFile;
using config::Scenario;
namespace {

Scenario load(const std::string& name) {
  estimation_sim::registerNormalSources();
  return loadScenarioFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/" + name + ".yaml");
}

void expectPoseRecovered(const std::string& name) {
  const Scenario scenario = load(name);
  const SimulationResult r = runScenario(scenario);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.targets.size(), scenario.targets.size());
  for (std::size_t k = 0; k < r.targets.size(); ++k) {
    const TargetResult& t = r.targets[k];
    EXPECT_TRUE(t.converged) << name << " target " << k << ": |e| " << t.feature_error_norm << " " << t.fault;
    EXPECT_LT(t.position_error, 6e-12) << name << " target " << k;
    EXPECT_LT(t.rotation_error, 3.5e-10) << name << " target " << k;
  }
  // The open loop ran with the estimator (the thesis's 100 frames) and never faulted.
  int excitation_frames = 0;
  for (const auto& row : r.trace) {
    excitation_frames += row.phase == Phase::Excitation;
    EXPECT_EQ(row.status.rfind("fault", 0), std::string::npos) << name << " frame " << row.time << ": " << row.status;
  }
  EXPECT_GE(excitation_frames, scenario.servo.excitation.iterations);
}

TEST(ModelFreeUnions, StraightLineRecoversThePoseOnTheTiltedUnion) {
  expectPoseRecovered("union_tilted_lobe_straight_line");
}

TEST(ModelFreeUnions, CurvedLineRecoversThePoseOnTheTiltedUnion) {
  expectPoseRecovered("union_tilted_lobe_curved_line");
}

TEST(ModelFreeUnions, CurvedLineRecoversThePoseOnATwoLobedUnion) { expectPoseRecovered("union_two_lobes_curved_line"); }

}  // namespace
}  // namespace sonoservo::sim
