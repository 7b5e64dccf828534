// Several sections in one image (issue #13 item 3, METHOD 10.3): two sections stacked into
// 2 x S5 = 10 features fix the six DOF that one section of a symmetric object cannot; on B-mode
// images each section has its own snake. Measured 2026-12-22 (Release tree).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

// Two ellipsoids side by side: each section alone is a nearly elliptic section of a symmetric
// object (five independent features); the pair is not symmetric.
std::string twoEllipsoids(const std::string& extra) {
  return R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.008, 0.006, 0.02], pose: [-0.012, 0.03, 0, 0.2, 0.1, 0]}
    - {type: ellipsoid, semi_axes: [0.006, 0.005, 0.015], pose: [0.012, 0.035, 0.002, -0.1, 0.3, 0.2]}
probe: {start_pose: [0.002, -0.001, 0.002, 0.03, -0.04, 0.02]}
targets: [{pose: [0, 0, 0, 0, 0, 0]}]
features: [xg, yg, alpha, sqrt_a, l1]
)" + extra;
}

SimulationResult runTwoSections(const std::string& yaml) {
  estimation_sim::registerNormalSources();
  imaging_sim::registerImagingModes();
  const config::Scenario s = config::scenarioFromYaml(YAML::Load(yaml));
  return runScenario(s);
}

// Exact sections, model normals: one section converges in the image but not in pose (measured
// 5 DOF fixed, 0.74 mm / 0.006 rad from the capture pose); two recover it (measured 1.07e-7 m /
// 2.5e-6 rad).
TEST(TwoSections, FixTheSixDofOneSymmetricSectionCannot) {
  const std::string control = "control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 1.0e-6}\n";
  const SimulationResult one = runTwoSections(twoEllipsoids("sections: 1\n" + control));
  const SimulationResult two = runTwoSections(twoEllipsoids("sections: 2\n" + control));
  ASSERT_TRUE(one.ok && two.ok) << one.error << two.error;
  EXPECT_EQ(one.targets[0].constrained_dofs, 5);
  EXPECT_EQ(two.targets[0].constrained_dofs, 6);
  std::cout << "one section: " << one.targets[0].position_error << " m / " << one.targets[0].rotation_error
            << " rad; two: " << two.targets[0].position_error << " m / " << two.targets[0].rotation_error << " rad\n";
  EXPECT_GT(one.targets[0].position_error + 0.01 * one.targets[0].rotation_error, 1e-4);
  EXPECT_LT(two.targets[0].position_error, 1.15 * 1.07e-7);
  EXPECT_LT(two.targets[0].rotation_error, 1.15 * 2.5e-6);
  EXPECT_EQ(two.labels.size(), 10u);
}

// Model-free (curved line, each section its own estimators) on binary images: measured 394
// frames to 1e-6, 2.73e-5 m / 6.59e-4 rad.
TEST(TwoSections, ModelFreeOnBinaryImagesRecoversThePose) {
  const SimulationResult r = runTwoSections(twoEllipsoids(R"(sections: 2
normals: curved_line
excitation: {velocity: [0.001, 0, -0.002, 0.01, 0.01, 0], iterations: 20}
control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 1.0e-6}
imaging: binary
probe_image: {width: 0.064, depth: 0.064, pixels: [640, 640]}
)"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_LT(r.targets[0].position_error, 1.15 * 2.73e-5);
  EXPECT_LT(r.targets[0].rotation_error, 1.15 * 6.59e-4);
}

// B-mode images: one snake per section, started from the exact sections, each tracking its own
// (the two keep their identities: s stays continuous). Model normals, to 2e-3: measured 303
// frames, |s - s*| 1.82e-3, pose 2.86 mm / 0.078 rad (the snakes' bias bounds it).
TEST(TwoSections, TwoSnakesTrackTwoSectionsOnBModeImages) {
  const SimulationResult r = runTwoSections(twoEllipsoids(R"(sections: 2
control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 2.0e-3}
imaging: bmode
probe_image: {width: 0.064, depth: 0.064, pixels: [640, 640]}
)"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.targets[0].iterations, 303, 10);
  EXPECT_LT(r.targets[0].position_error, 1.15 * 2.86e-3);
  EXPECT_LT(r.targets[0].rotation_error, 1.15 * 0.078);
  // No swap: the first section's centroid (xg) never jumps to the other's (24 mm apart).
  double previous = std::nan("");
  for (const auto& row : r.trace) {
    if (row.s.size() != 10) continue;
    if (std::isfinite(previous)) {
      ASSERT_LT(std::abs(row.s[0] - previous), 2e-3) << "t = " << row.time;
    }
    previous = row.s[0];
  }
}

TEST(TwoSections, BModeWithoutAPhantomCannotStartTwoSnakes) {
  const std::string yaml = R"(
volume: {generate: {shape: egg, spacing: 5.0e-4, seed: 1}, kind: intensity}
probe: {start_pose: [0, 0, 0, 0, 0, 0]}
targets: [{pose: [0, 0, 0, 0, 0, 0]}]
features: [xg, yg, alpha, sqrt_a, l1]
sections: 2
normals: curved_line
excitation: {velocity: [0.001, 0, -0.002, 0.01, 0.01, 0], iterations: 20}
imaging: bmode
probe_image: {seed_point: [0, 0.025]}
)";
  try {
    config::scenarioFromYaml(YAML::Load(yaml));
    FAIL() << "accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sections: 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sonoservo::sim
