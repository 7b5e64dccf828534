#include <gtest/gtest.h>

#include <filesystem>

#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
// The scenario types live in the configuration library.
using config::ConfigError;
using config::loadScenarioFile;
using config::Scenario;
using config::scenarioFromYaml;
namespace {

Scenario load(const std::string& name) {
  estimation_sim::registerNormalSources();
  imaging_sim::registerImagingModes();
  return loadScenarioFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/" + name + ".yaml");
}

TEST(ModelFree, CurvedLineReachesTheTargetAndEstimatesNormals) {
  const SimulationResult r = runScenario(load("ellipsoid_curved_line"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_LT(r.targets[0].feature_error_norm, 1e-6);
  EXPECT_LT(r.targets[0].iterations, 520);  // ideal exponential decay: 470
  EXPECT_LT(r.targets[0].final_normal_error_mean_deg, 1.0);
}

TEST(ModelFree, StillPeriodBetweenTargetsKeepsTheEstimatorUsable) {
  const SimulationResult r = runScenario(load("ellipsoid_two_targets_hold"));
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.targets.size(), 2u);
  EXPECT_LT(r.targets[1].feature_error_norm, 1e-6);
  for (const auto& row : r.trace) EXPECT_TRUE(row.velocity.allFinite());
}

TEST(ModelFree, MissingExcitationIsAConfigError) {
  Scenario s = load("ellipsoid_curved_line");
  YAML::Node root = YAML::LoadFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/ellipsoid_curved_line.yaml");
  root.remove("excitation");
  EXPECT_THROW(scenarioFromYaml(root), ConfigError);
}

TEST(BMode, RenderedImagesAndSnakeInTheLoopConverge) {
  Scenario s = load("ellipsoid_model_l1_bmode");
  s.servo.control.max_iterations = 200;
  Perception perception = makeDefaultPerception(s);
  const SimulationResult r = runScenario(s, perception);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].fault.empty()) << r.targets[0].fault;
  const double start = r.trace.front().error.head<2>().norm(), end = r.trace.back().error.head<2>().norm();
  EXPECT_LT(end, 0.1 * start);  // centroid error: 10.6 mm down to the segmentation noise floor

  const auto dir = std::filesystem::temp_directory_path() / "sonoservo_bmode_snapshots";
  std::filesystem::create_directories(dir);
  const auto files = writeSnapshots(s, r, *perception.sensor, dir.string());
  ASSERT_EQ(files.size(), 3u);  // initial, target_1, reached_1
  for (const auto& f : files) EXPECT_GT(std::filesystem::file_size(f), 10000u) << f;
  std::filesystem::remove_all(dir);
}

TEST(BMode, ExactSensorsWriteNoSnapshots) {
  const Scenario s = load("ellipsoid_model_l1");
  Perception perception = makeDefaultPerception(s);
  EXPECT_FALSE(perception.sensor->writeSnapshot(s.world.start_pose, {}, {}, "/tmp/unused.png"));
}

}  // namespace
}  // namespace sonoservo::sim
