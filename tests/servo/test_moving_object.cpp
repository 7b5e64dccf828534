// Moving objects (issue #13): `motion:` moves the phantom, `compensation:` feeds the object's
// estimated feature motion forward. Each case runs the same scenario with and without
// compensation; the tracking figures of summary.json (TargetResult) are compared. Measured
// 2026-12-22 (Release tree); bounds about 1.15x of the measured values.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

using config::scenarioFromYaml;
using Type = MotionCompensationParameters::Type;

config::Scenario shippedBreathing() {
  return config::loadScenarioFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/ellipsoid_breathing.yaml");
}

TargetResult runWith(config::Scenario& s, Type type) {
  s.servo.compensation.type = type;
  const SimulationResult r = runScenario(s);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.targets.empty());
  if (!r.targets.empty())
    std::cout << compensationTypeName(type) << ": tracking RMS |s - s*| " << r.targets.front().tracking_error_rms
              << ", pose " << r.targets.front().tracking_position_error_rms << " m / "
              << r.targets.front().tracking_rotation_error_rms << " rad over " << r.targets.front().tracking_frames
              << " frames; force mean " << r.targets.front().force_mean << " N, RMS error "
              << r.targets.front().force_rms_error << " N, max " << r.targets.front().max_force << " N\n";
  for (const auto& row : r.trace) EXPECT_TRUE(row.object.has_value());  // the trace carries the motion
  return r.targets.empty() ? TargetResult{} : r.targets.front();
}

// The shipped breathing case: 10 mm out of plane and 3 mm lateral, 4 s period. Measured RMS
// |s - s*| over the tracking window: none 2.71e-3 (never within 1e-3: the second half),
// kalman 2.09e-4, periodic 1.84e-4.
TEST(MovingObject, BreathingCompensatedTracksAtLeastThreeTimesCloser) {
  config::Scenario s = shippedBreathing();
  ASSERT_TRUE(s.world.motion.moving());
  ASSERT_EQ(s.servo.compensation.type, Type::Periodic);
  const TargetResult none = runWith(s, Type::None);
  const TargetResult kalman = runWith(s, Type::Kalman);
  const TargetResult periodic = runWith(s, Type::Periodic);
  EXPECT_FALSE(none.converged);  // the plain law lags the motion by more than the tolerance
  EXPECT_GT(none.tracking_error_rms, 0.85 * 2.71e-3);
  EXPECT_TRUE(kalman.converged);
  EXPECT_TRUE(periodic.converged);
  EXPECT_LT(kalman.tracking_error_rms, 1.15 * 2.09e-4);
  EXPECT_LT(periodic.tracking_error_rms, 1.15 * 1.84e-4);
  EXPECT_LT(3 * kalman.tracking_error_rms, none.tracking_error_rms);
  EXPECT_LT(3 * periodic.tracking_error_rms, none.tracking_error_rms);
}

// A tray moved by hand (waypoints, translation and rotation) under an asymmetric union seen with six
// features: the pose relative to the moving object is held. Measured: none 9.27 RMS |s - s*| (phi2
// dominates), 1.06 mm / 0.111 rad; kalman 0.204, 1.53e-5 m / 1.53e-4 rad.
const char* kMovingTray = R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.012, 0.02, 0.03]}
    - {type: sphere, radius: 0.008, pose: [0.01, -0.006, 0.005, 0, 0, 0]}
    - {type: ellipsoid, semi_axes: [0.004, 0.006, 0.012], pose: [-0.01, 0.012, -0.004, 0.3, 0.2, 0.1]}
  combine: union
probe: {start_pose: [0.002, 0.0, 0.001, 0.03, 0.02, -0.02]}
targets: [{pose: [0.001, 0.001, 0.0, 0.0, 0.05, -0.05]}]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
control: {gain: 0.7, period: 0.04, max_iterations: 1200, tolerance: 1.0e-3, run_to_horizon: true}
motion:
  type: waypoints
  times: [26, 30, 34, 38]
  poses: [[0, 0, 0, 0, 0, 0], [0.005, 0, -0.004, 0, 0.03, 0], [0.002, 0.002, 0.003, 0.02, 0, -0.03], [0, 0, 0, 0, 0, 0]]
)";

TEST(MovingObject, SixFeaturesHoldThePoseOnAMovedTray) {
  config::Scenario s = scenarioFromYaml(YAML::Load(kMovingTray));
  const TargetResult none = runWith(s, Type::None);
  const TargetResult kalman = runWith(s, Type::Kalman);
  EXPECT_GT(none.tracking_position_error_rms, 0.85 * 1.06e-3);
  EXPECT_LT(kalman.tracking_position_error_rms, 1.15 * 1.53e-5);
  EXPECT_LT(kalman.tracking_rotation_error_rms, 1.15 * 1.53e-4);
  EXPECT_LT(3 * kalman.tracking_error_rms, none.tracking_error_rms);
}

// In contact at 2 N under force control, the organ moving under a still skin (lateral and
// elevation, a tilt): the force loop keeps 2 N and the feed-forward the section. Measured: none
// 2.51e-3, kalman 2.22e-4; force mean 1.9992 N, RMS error 0.0513 N, max 2.20 N (kalman).
const char* kMovingContact = R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0.045, 0, 0, 0, 0]}
probe: {start_pose: [0.003, -0.002, 0.004, 0.08, -0.1, 0.02]}
targets: [{pose: [0, 0.002, 0, 0, 0.05, 0]}]
features: [xg, yg, alpha, sqrt_a, l1]
control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 1.0e-3, run_to_horizon: true}
contact:
  plane: {point: [0, 0, 0], normal: [0, -1, 0]}
  stiffness: 1000
  damping: 10
force_sensor: {force_noise: 0.05, torque_noise: 0.002, seed: 1}
force: {axis: y, desired: 2.0, gain: 0.01, max: 6.0}
motion: {type: periodic, amplitude: [0.004, 0, 0.006, 0, 0.03, 0], period: 5.0, centre: [0, 0.045, 0]}
)";

TEST(MovingObject, InContactTheOrganMovesUnderTheSkin) {
  config::Scenario s = scenarioFromYaml(YAML::Load(kMovingContact));
  const TargetResult none = runWith(s, Type::None);
  const TargetResult kalman = runWith(s, Type::Kalman);
  EXPECT_LT(3 * kalman.tracking_error_rms, none.tracking_error_rms);
  EXPECT_LT(kalman.tracking_error_rms, 1.15 * 2.22e-4);
  EXPECT_NEAR(kalman.force_mean, 2.0, 0.01);
  EXPECT_LT(kalman.force_rms_error, 0.1);
  EXPECT_LT(kalman.max_force, 6.0);
}

// Without `motion:` nothing moves and no tracking figures or object columns are reported.
TEST(MovingObject, StaticRunsReportNoTracking) {
  config::Scenario s = shippedBreathing();
  s.world.motion = ObjectMotion();
  const SimulationResult r = runScenario(s);
  ASSERT_FALSE(r.targets.empty());
  EXPECT_EQ(r.targets.front().tracking_frames, 0);
  EXPECT_TRUE(std::isnan(r.targets.front().tracking_error_rms));
  EXPECT_FALSE(r.hasObjectMotion());
}

std::string movingErrorOf(const std::string& extra) {
  try {
    scenarioFromYaml(
        YAML::Load(std::string(kMovingContact).substr(0, std::string(kMovingContact).find("motion:")) + extra));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(MovingObject, BadKeysAreNamed) {
  EXPECT_NE(movingErrorOf("motion: {type: sway}").find("motion.type"), std::string::npos);
  EXPECT_NE(
      movingErrorOf("motion: {type: periodic, amplitude: [0, 0, 0.01, 0, 0, 0], period: -4}").find("motion.period"),
      std::string::npos);
  EXPECT_NE(movingErrorOf("motion: {type: periodic, amplitude: [0, 0, 0.01], period: 4}").find("motion.amplitude"),
            std::string::npos);
  EXPECT_NE(movingErrorOf("motion: {type: waypoints, times: [1, 1], poses: [[0,0,0,0,0,0],[0,0,0,0,0,0]]}")
                .find("increase strictly"),
            std::string::npos);
  EXPECT_NE(movingErrorOf("motion: {type: waypoints, times: [1, 2], poses: [[0,0,0,0,0,0]]}").find("motion.poses"),
            std::string::npos);
  EXPECT_NE(
      movingErrorOf("motion: {type: periodic, amplitude: [0,0,0,0,0,0], period: 4, speed: 2}").find("motion.speed"),
      std::string::npos);
  EXPECT_NE(movingErrorOf("compensation: periodic").find("needs its period"), std::string::npos);
  EXPECT_NE(movingErrorOf("compensation: lms").find("compensation"), std::string::npos);
  EXPECT_NE(movingErrorOf("compensation: {type: kalman, measurement_sigma: 0}").find("measurement_sigma"),
            std::string::npos);
  EXPECT_NE(movingErrorOf("compensation: {type: periodic, period: 4, harmonics: 40}").find("harmonics"),
            std::string::npos);
  EXPECT_EQ(movingErrorOf("compensation: none"), "");
}

}  // namespace
}  // namespace sonoservo::sim
