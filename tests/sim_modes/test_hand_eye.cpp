// A wrong hand-eye estimate (scenario `hand_eye:`): the controller sends the probe twist to the
// flange through its estimate, so the probe moves with the twist seen through the error, and the
// model-free estimators' odometry is the estimate's. F1 (curved line on the ellipsoid) with
// errors of 0, 2, 5, 10 mm and 1, 3, 5 degrees: the table of docs/results.md ("Hand-eye error"),
// each row's figures asserted (iterations within max(3, 1 %), the final mean normal error within
// 10 %). Measured 2026-12-21, Release tree.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

struct HandEyeCase {
  std::string name;
  double millimetres = 0, degrees = 0;  ///< along / about (1, 1, 1) / sqrt(3), probe frame
  int iterations = 0;                   ///< measured, to |s - s*| < 1e-6
  double normal_error = 0;  ///< measured mean angle of the estimated normals to the true ones at the end, deg
};

void PrintTo(const HandEyeCase& c, std::ostream* os) { *os << c.name; }

// F1 with `hand_eye:` appended: the probe 12 cm along the flange's Z, the estimate off by the case.
config::Scenario withHandEye(const HandEyeCase& c) {
  estimation_sim::registerNormalSources();
  const std::string dir = std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios";
  std::ifstream in(dir + "/ellipsoid_curved_line.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const double t = c.millimetres * 1e-3 / std::sqrt(3.0), r = c.degrees * std::numbers::pi / 180 / std::sqrt(3.0);
  text << "\nhand_eye: {flange_T_probe: [0, 0, 0.12, 0, 0, 0], error: [" << t << ", " << t << ", " << t << ", " << r
       << ", " << r << ", " << r << "]}\n";
  return config::scenarioFromYaml(YAML::Load(text.str()), "hand_eye_" + c.name, dir);
}

class HandEye : public ::testing::TestWithParam<HandEyeCase> {};

TEST_P(HandEye, ModelFreeServoDegradesAsMeasured) {
  const HandEyeCase& c = GetParam();
  const SimulationResult r = runScenario(withHandEye(c));
  ASSERT_EQ(r.targets.size(), 1u) << r.error;
  const TargetResult& t = r.targets[0];
  std::cout << "hand-eye " << c.millimetres << " mm / " << c.degrees << " deg: converged " << t.converged
            << ", iterations " << t.iterations << ", |s - s*| " << t.feature_error_norm << ", position error "
            << t.position_error << " m, rotation error " << t.rotation_error << " rad, normal error "
            << t.final_normal_error_mean_deg << " deg\n";
  EXPECT_TRUE(t.converged) << t.fault;
  EXPECT_NEAR(t.iterations, c.iterations, std::max(3, c.iterations / 100));
  EXPECT_LT(t.feature_error_norm, 1e-6);
  EXPECT_NEAR(t.final_normal_error_mean_deg, c.normal_error, 0.1 * c.normal_error);
}

INSTANTIATE_TEST_SUITE_P(Errors, HandEye,
                         ::testing::Values(HandEyeCase{"exact", 0, 0, 502, 0.749}, HandEyeCase{"2mm", 2, 0, 488, 0.933},
                                           HandEyeCase{"5mm", 5, 0, 432, 1.181}, HandEyeCase{"10mm", 10, 0, 673, 8.959},
                                           HandEyeCase{"1deg", 0, 1, 482, 1.218}, HandEyeCase{"3deg", 0, 3, 457, 1.902},
                                           HandEyeCase{"5deg", 0, 5, 491, 3.408},
                                           HandEyeCase{"5mm_3deg", 5, 3, 545, 6.930}),
                         [](const auto& info) { return info.param.name; });

TEST(HandEyeKeys, AreCheckedAndNameTheKey) {
  const std::string base =
      "phantom: {shapes: [{type: sphere, radius: 0.01}]}\nprobe: {start_pose: [0, 0, 0.002, 0, 0, 0]}\n"
      "targets: [{pose: [0, 0, 0, 0, 0, 0]}]\nfeatures: [xg, yg, sqrt_a]\n";
  auto error = [&](const std::string& extra) {
    try {
      config::scenarioFromYaml(YAML::Load(base + extra));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("hand_eye: {flange_T_probe: [0, 0, 0.1, 0, 0, 0]}\n"), "");
  EXPECT_NE(error("hand_eye: {error: [0, 0, 0, 0, 0, 0]}\n").find("hand_eye.flange_T_probe"), std::string::npos);
  EXPECT_NE(
      error("hand_eye: {flange_T_probe: [0, 0, 0.1, 0, 0, 0], error: [0.2, 0, 0, 0, 0, 0]}\n").find("hand_eye.error"),
      std::string::npos);
  EXPECT_NE(
      error("hand_eye: {flange_T_probe: [0, 0, 0.1], error: [0, 0, 0, 0, 0, 0]}\n").find("hand_eye.flange_T_probe"),
      std::string::npos);
  EXPECT_NE(error("hand_eye: {flange: [0, 0, 0.1, 0, 0, 0]}\n").find("hand_eye.flange"), std::string::npos);
  const config::Scenario s = config::scenarioFromYaml(
      YAML::Load(base + "hand_eye: {flange_T_probe: [0, 0, 0.1, 0, 0, 0], error: [0.001, 0, 0, 0, 0, 0]}\n"));
  EXPECT_NEAR(s.world.flange_T_probe.translation.z(), 0.1, 1e-15);
  EXPECT_NEAR((s.world.flange_T_probe.inverse() * s.servo.flange_T_probe).translation.x(), 0.001, 1e-15);
}

}  // namespace
}  // namespace sonoservo::sim
