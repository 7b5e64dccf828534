// The thesis's rankings of the three five-feature sets (SCENARIOS B1-B6, thesis 5.2.1): decoupling
// phi1 > l1/sqrt(a) > l1, noise robustness l1 > l1/sqrt(a) > phi1. Measured here with model
// normals from the shipped start and from a larger offset, and under 0.3 mm of noise. What the
// measurements show (docs/results.md, "Rankings of the three S5 sets"): for elliptic sections the
// three sets are functions of one another, s' = g(s), so L' = J L and, with five features of rank
// 5, pinv(J L) J = pinv(L): the law commands the same twist to first order, and the noise reaches
// the twist unchanged. The sets differ only through the second-order remainder of g at large
// errors, which these measurements bound.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <optional>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

config::Scenario load(const std::string& name) {
  return config::loadScenarioFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/" + name + ".yaml");
}

/// Path length of the probe's position (or rotation vector) over its net change: 1 is a straight
/// line, the decoupled ideal; the thesis's "coupling" shows as curved paths and crossings.
double pathRatio(const SimulationResult& r, int first) {
  double length = 0;
  for (std::size_t k = 1; k < r.trace.size(); ++k)
    length += (r.trace[k].pose.segment<3>(first) - r.trace[k - 1].pose.segment<3>(first)).norm();
  return length / (r.trace.back().pose.segment<3>(first) - r.trace.front().pose.segment<3>(first)).norm();
}

int thetaCrossings(const SimulationResult& r) {  // sign changes of theta_uy - theta_uz
  int n = 0;
  for (std::size_t k = 1; k < r.trace.size(); ++k)
    n += (r.trace[k].pose[4] - r.trace[k].pose[5]) * (r.trace[k - 1].pose[4] - r.trace[k - 1].pose[5]) < 0;
  return n;
}

struct ServoRun {
  int iterations;
  double position_ratio, rotation_ratio;
  int crossings;
};

ServoRun servo(const std::string& file, const std::optional<Pose>& start) {
  config::Scenario s = load(file);
  if (start) s.world.start_pose = *start;
  const SimulationResult r = runScenario(s);
  EXPECT_TRUE(r.ok) << file << ": " << r.error;
  const ServoRun run{r.targets.at(0).iterations, pathRatio(r, 0), pathRatio(r, 3), thetaCrossings(r)};
  std::printf("[rankings] %-32s %s: %d iterations, path ratio position %.4f rotation %.4f, theta_uy/uz crossings %d\n",
              file.c_str(), start ? "large offset" : "shipped start", run.iterations, run.position_ratio,
              run.rotation_ratio, run.crossings);
  return run;
}

TEST(FeatureRankings, TheThreeSetsMoveTheProbeAlikeFromTheShippedStart) {
  const ServoRun l1 = servo("ellipsoid_model_l1", std::nullopt);
  EXPECT_NEAR(l1.position_ratio, 1.0404, 1e-3);  // docs/results.md quotes 1.040 and 1.001
  EXPECT_NEAR(l1.rotation_ratio, 1.0013, 1e-3);
  for (const char* other : {"ellipsoid_model_l1_over_sqrt_a", "ellipsoid_model_phi1"}) {
    const ServoRun r = servo(other, std::nullopt);
    EXPECT_EQ(r.iterations, l1.iterations);
    EXPECT_NEAR(r.position_ratio, l1.position_ratio, 1e-3);  // measured: equal to 4 digits (1.040)
    EXPECT_NEAR(r.rotation_ratio, l1.rotation_ratio, 1e-3);  // 1.001
    EXPECT_EQ(r.crossings, l1.crossings);                    // none
  }
}

TEST(FeatureRankings, FromALargerOffsetPhi1IsSlightlyStraighterAsTheThesisRanks) {
  // 2.8 cm and 1.4 rad from the target, twice the shipped offset: the second-order remainder shows.
  const Pose start = Pose::fromVector(std::array<double, 6>{0.012, -0.010, 0.025, 0.6, -0.9, 0.8});
  const ServoRun l1 = servo("ellipsoid_model_l1", start);
  const ServoRun ratio = servo("ellipsoid_model_l1_over_sqrt_a", start);
  const ServoRun phi1 = servo("ellipsoid_model_phi1", start);
  // Measured 2026-12-24: position path ratios 1.1105 / 1.1097 / 1.0907, rotation 1.0271 / 1.0267 /
  // 1.0162 (l1, l1/sqrt(a), phi1), 497 / 498 / 498 iterations, no crossing: the thesis's order, by
  // 1.8 % of path at most, and l1/sqrt(a) barely apart from l1.
  EXPECT_NEAR(l1.position_ratio, 1.1105, 1e-3);  // the figures docs/results.md quotes
  EXPECT_NEAR(ratio.position_ratio, 1.1097, 1e-3);
  EXPECT_NEAR(phi1.position_ratio, 1.0907, 1e-3);
  EXPECT_NEAR(l1.rotation_ratio, 1.0271, 1e-3);
  EXPECT_NEAR(ratio.rotation_ratio, 1.0267, 1e-3);
  EXPECT_NEAR(phi1.rotation_ratio, 1.0162, 1e-3);
  EXPECT_LT(phi1.position_ratio, ratio.position_ratio - 0.015);
  EXPECT_LT(phi1.rotation_ratio, ratio.rotation_ratio - 0.008);
  EXPECT_LE(ratio.position_ratio, l1.position_ratio);
  EXPECT_LE(ratio.rotation_ratio, l1.rotation_ratio);
  EXPECT_GT(ratio.position_ratio, l1.position_ratio - 2e-3);
  for (const ServoRun* r : {&l1, &ratio, &phi1}) {
    EXPECT_NEAR(r->iterations, 498, 3);
    EXPECT_EQ(r->crossings, 0);
  }
}

/// RMS of the commanded linear and angular velocity over the last `rows` frames (all noise: the
/// error sits on its floor).
std::pair<double, double> velocityNoise(const std::string& file, int rows) {
  const SimulationResult r = runScenario(load(file));
  double v2 = 0, w2 = 0;
  for (std::size_t k = r.trace.size() - rows; k < r.trace.size(); ++k) {
    v2 += r.trace[k].velocity.head<3>().squaredNorm();
    w2 += r.trace[k].velocity.tail<3>().squaredNorm();
  }
  const std::pair<double, double> out{std::sqrt(v2 / rows), std::sqrt(w2 / rows)};
  std::printf("[rankings] %-38s velocity noise over the last %d frames: %.4g m/s, %.4g rad/s\n", file.c_str(), rows,
              out.first, out.second);
  return out;
}

TEST(FeatureRankings, UnderNoiseTheThreeSetsCommandTheSameVelocityNoise) {
  const auto l1 = velocityNoise("ellipsoid_model_l1_noise", 200);  // B4
  // Measured 2026-12-24: 1.751e-4 / 1.750e-4 / 1.748e-4 m/s and 6.93e-3 / 6.93e-3 / 6.97e-3 rad/s.
  EXPECT_NEAR(l1.first, 1.751e-4, 0.02 * 1.751e-4);
  EXPECT_NEAR(l1.second, 6.93e-3, 0.02 * 6.93e-3);
  for (const char* other : {"ellipsoid_model_l1_over_sqrt_a_noise", "ellipsoid_model_phi1_noise"}) {  // B5, B6
    const auto r = velocityNoise(other, 200);
    EXPECT_NEAR(r.first, l1.first, 0.01 * l1.first);
    EXPECT_NEAR(r.second, l1.second, 0.01 * l1.second);
  }
}

}  // namespace
}  // namespace sonoservo::sim
