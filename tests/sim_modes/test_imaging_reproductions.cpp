// Thesis 5.3 (U1, U2) and 5.4 (V1) on images, model-free (docs/results.md, "Imaging in the loop"). The
// 5.3 runs are shortened to 300 servo frames per target (they settle within about 250).
#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
// The scenario types live in the configuration library.
using config::loadScenarioFile;
using config::Scenario;
namespace {

Scenario load(const std::string& name) {
  estimation_sim::registerNormalSources();
  imaging_sim::registerImagingModes();
  return loadScenarioFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/" + name + ".yaml");
}

// RMS of each feature error over the last `frames` servo frames of a target.
Eigen::VectorXd tailRms(const SimulationResult& r, int target, int frames) {
  std::vector<const TraceRow*> rows;
  for (const auto& row : r.trace)
    if (row.target == target && row.phase == Phase::Servo && row.error.size() > 0) rows.push_back(&row);
  const std::size_t from = rows.size() > static_cast<std::size_t>(frames) ? rows.size() - frames : 0;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(r.labels.size());
  for (std::size_t i = from; i < rows.size(); ++i) sum += rows[i]->error.cwiseAbs2();
  return (sum / static_cast<double>(rows.size() - from)).cwiseSqrt();
}

void expectBothEggTargetsReached(const std::string& name) {
  Scenario s = load(name);
  s.servo.control.max_iterations = 300;
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.targets.size(), 2u);
  for (int t = 0; t < 2; ++t) {
    SCOPED_TRACE("target " + std::to_string(t + 1));
    const auto& target = r.targets[t];
    EXPECT_TRUE(target.fault.empty()) << target.fault;
    // s* is the snake's answer on the image acquired at the target; no phantom, so no exact s*.
    EXPECT_EQ(target.exact_desired_features.size(), 0);
    const Eigen::VectorXd floor = tailRms(r, t, 100);
    EXPECT_LT(floor.head<2>().maxCoeff(), 1.0e-4);  // centroid within 0.1 mm RMS (start: 1-4 mm)
    EXPECT_LT(floor[2], 0.02);                      // alpha (rad)
    EXPECT_LT(floor.tail<2>().maxCoeff(), 2.0e-4);  // sqrt_a, l1 within 0.2 mm RMS (start: up to 7.5 mm)
  }
  for (const auto& row : r.trace) ASSERT_TRUE(row.velocity.allFinite());
}

TEST(ImagingReproduction, EggCurvedLineReachesBothTargets_U1) {
  expectBothEggTargetsReached("egg_curved_line_two_targets");
}
TEST(ImagingReproduction, EggStraightLineReachesBothTargets_U2) {
  expectBothEggTargetsReached("egg_straight_line_two_targets");
}

// V1 on binary images: s* captured from the target image agrees with the exact section, and the
// excitation sees every frame.
TEST(ImagingReproduction, BinaryAsymmetricObjectCapturesSixFeaturesFromImages_V1) {
  Scenario s = load("binary_curved_line_6features");
  s.servo.control.max_iterations = 50;
  s.targets.resize(1);
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& t = r.targets.at(0);
  ASSERT_EQ(t.exact_desired_features.size(), 6);
  const Eigen::VectorXd d = t.desired_features - t.exact_desired_features;
  EXPECT_LT(d.head<2>().norm(), 2e-5);                                      // centroid, m
  EXPECT_LT(std::abs(d[2]), 5e-3);                                          // alpha, rad
  EXPECT_LT(d.segment<2>(3).cwiseAbs().maxCoeff(), 5e-5);                   // sqrt_a, l1, m
  EXPECT_LT(std::abs(d[5]), 0.05 * std::abs(t.exact_desired_features[5]));  // phi2, the fragile one
  for (const auto& row : r.trace)
    if (row.phase == Phase::Excitation) {  // braces: EXPECT_* is an if/else (-Wdangling-else)
      EXPECT_EQ(row.status, "excitation");
    }
}

// V1 on binary images, first target in full (3500 frames): the pose is recovered. Measured
// 2.52e-4 m / 6.96e-4 rad (the binary pixel grid's floor, image below the face; thesis 1.5e-5 m /
// 6.8e-3 rad); bounds 1.5x.
TEST(ImagingReproduction, BinaryAsymmetricObjectRecoversThePose_V1) {
  Scenario s = load("binary_curved_line_6features");
  s.targets.resize(1);
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& t = r.targets.at(0);
  EXPECT_TRUE(t.fault.empty()) << t.fault;
  EXPECT_LT(t.position_error, 1.5 * 2.52e-4);
  EXPECT_LT(t.rotation_error, 1.5 * 6.96e-4);
}

// X4 in contact (pear_contact_x4): the same run with the estimator updated every frame, as the
// thesis does, does not recover the pose: near the target the probe creeps and the updates fit
// the pixel noise. Measured without the gate 2.65 mm / 0.150 rad, final mean normal error 27.5 deg
// (with it: 2.0e-5 m / 2.1e-3 rad, 4.2 deg; tests/scenarios); bounds at about 0.7x of the measured.
TEST(ImagingReproduction, X4WithoutTheUpdateGateDoesNotRecoverThePose) {
  Scenario s = load("pear_contact_x4");
  ASSERT_TRUE(s.servo.estimator.has_value());
  ASSERT_GT(s.servo.estimator->gate.min_motion, 0.0);
  s.servo.estimator->gate.min_motion = 0.0;
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& t = r.targets.at(0);
  EXPECT_GT(t.position_error, 1.8e-3);
  EXPECT_GT(t.rotation_error, 0.1);
  EXPECT_GT(t.final_normal_error_mean_deg, 19.0);
}

}  // namespace
}  // namespace sonoservo::sim
