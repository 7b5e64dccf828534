// Six features on a random asymmetric union whose start lies on the other sheet of the folded
// pose-to-features map (issue #16, item 5; docs/results.md, "Folds on random asymmetric unions"):
// the plain law converges in feature space at another pose; the normalised third-order invariant
// I3 / a^5 as the sixth feature, and the mean interaction matrix with it, recover the target pose.
// The case is case_11_3 of `model_free_union_batch --seed 11` (model normals). Measured
// 2026-12-24, Release tree; bounds stated per check.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <string>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

const char* kFoldCase = R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.0119763, 0.0213368, 0.0305124], pose: [0, 0, 0, -0.258917, -0.347967, 0]}
    - {type: ellipsoid, semi_axes: [0.00739631, 0.00451026, 0.0106483], pose: [-0.00562802, -0.0159735, -0.000803616, -0.295531, -0.287679, -1.43298]}
probe: {start_pose: [-0.00168911, 0.00222756, -0.000293392, -0.0286208, 0.000712788, 0.0953339]}
targets:
  - {pose: [-0.00163241, 0.00175925, -0.00130742, -0.0199995, -0.0243453, 0.0554377]}
  - {pose: [-0.00106744, 0.00165946, -0.00318877, -0.0302889, -0.0407479, 0.0633471]}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}
contour_points: 400
)";

/// Worst position and rotation error over the targets, and whether every target was reached.
struct Outcome {
  bool reached = true;
  double position = 0, rotation = 0;
};

Outcome run(const std::string& features, const std::string& interaction) {
  const std::string yaml = std::string(kFoldCase) + "normals: model\nfeatures: [" + features +
                           "]\ncontrol: {gain: 0.2, period: 0.04, max_iterations: 3000, tolerance: 1.0e-7, "
                           "interaction: " +
                           interaction + "}\n";
  const SimulationResult r = runScenario(config::scenarioFromYaml(YAML::Load(yaml)));
  Outcome o;
  for (const auto& t : r.targets) {
    o.reached = o.reached && t.converged;
    o.position = std::max(o.position, t.position_error);
    o.rotation = std::max(o.rotation, t.rotation_error);
  }
  std::printf("[folds] %s, interaction %s: %s, worst pose error %.3g m / %.3g rad\n", features.c_str(),
              interaction.c_str(), o.reached ? "both targets reached" : "NOT reached", o.position, o.rotation);
  return o;
}

TEST(FoldRemedies, ThePlainLawEndsAtAnotherPoseWithTheSameFeatures) {
  const Outcome plain = run("xg, yg, alpha, sqrt_a, l1, phi2", "current");
  EXPECT_TRUE(plain.reached);                 // |s - s*| below 1e-7: a pose with the target's features
  EXPECT_GT(plain.position, 0.85 * 1.03e-2);  // measured 1.03e-2 m / 0.270 rad
  EXPECT_GT(plain.rotation, 0.85 * 0.270);
}

TEST(FoldRemedies, TheNormalisedThirdOrderInvariantRecoversThePose) {
  const Outcome i3 = run("xg, yg, alpha, sqrt_a, l1, i3_over_a5", "current");
  EXPECT_TRUE(i3.reached);
  EXPECT_LT(i3.position, 3 * 6.8e-9);  // measured 6.8e-9 m / 4.5e-7 rad
  EXPECT_LT(i3.rotation, 3 * 4.5e-7);
  const Outcome both = run("xg, yg, alpha, sqrt_a, l1, i3_over_a5", "mean");
  EXPECT_TRUE(both.reached);
  EXPECT_LT(both.position, 3 * 1.22e-7);  // measured 1.22e-7 m / 8.6e-7 rad
  EXPECT_LT(both.rotation, 3 * 8.6e-7);
}

TEST(FoldRemedies, TheMeanMatrixNeedsTheTargetsNormals) {
  const std::string yaml = std::string(kFoldCase) +
                           "features: [xg, yg, alpha, sqrt_a, l1, phi2]\ncontrol: {interaction: mean}\n"
                           "normals: curved_line\n";
  YAML::Node node = YAML::Load(yaml);
  EXPECT_THROW(
      {
        try {
          (void)config::scenarioFromYaml(node);
        } catch (const config::ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("control.interaction"), std::string::npos) << e.what();
          throw;
        }
      },
      config::ConfigError);
  node = YAML::Load(std::string(kFoldCase) +
                    "features: [xg, yg, alpha, sqrt_a, l1, phi2]\ncontrol: {interaction: sideways}\n");
  try {
    (void)config::scenarioFromYaml(node);
    ADD_FAILURE() << "an unknown interaction was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("control.interaction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sonoservo::sim
