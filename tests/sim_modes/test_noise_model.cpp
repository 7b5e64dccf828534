// The thesis's contour noise model (`noise.model: xy`, independent noise on x and y of each
// point) beside the project's default (`radial`, on the polar radius, redrawn when it would
// self-intersect), and what it does: how often the polygon self-intersects, what the loop does
// with such frames, and the features' and normals' noise where it runs (issue #16, item 3;
// docs/results.md, "The thesis's noise model"). Fixed seeds, so the counts are exact; bounds are
// stated per check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/core/contour.hpp"
#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/sim/perception.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

using config::NoiseModel;
using config::NoiseSettings;

config::Scenario load(const std::string& name) {
  estimation_sim::registerNormalSources();
  return config::loadScenarioFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/" + name + ".yaml");
}

/// Share of `draws` noisy sections (400 points) at the B4 start pose that self-intersect.
double selfIntersectingShare(double sigma, NoiseModel model, int draws) {
  const config::Scenario s = load("ellipsoid_model_l1_noise");
  SlicerSensor sensor(s.world.phantom, s.world.contour_points, NoiseSettings{sigma, 3, model});
  int crossing = 0;
  for (int k = 0; k < draws; ++k)
    for (const Contour& c : sensor.observe(s.world.start_pose)) crossing += core::isSelfIntersecting(c.points);
  return static_cast<double>(crossing) / draws;
}

TEST(NoiseModel, IndependentXyNoiseSelfIntersectsAtTheThesisAmplitude) {
  // The section at B4's start is about 110 mm round, so its 400 points are 0.28 mm apart.
  const double xy_03 = selfIntersectingShare(3e-4, NoiseModel::Xy, 200);
  const double xy_01 = selfIntersectingShare(1e-4, NoiseModel::Xy, 200);
  const double xy_003 = selfIntersectingShare(3e-5, NoiseModel::Xy, 200);
  const double radial_03 = selfIntersectingShare(3e-4, NoiseModel::Radial, 200);
  std::printf("[noise] self-intersecting share, xy: 0.3 mm %.3f, 0.1 mm %.3f, 0.03 mm %.3f; radial 0.3 mm %.3f\n",
              xy_03, xy_01, xy_003, radial_03);
  EXPECT_EQ(xy_03, 1.0);   // every frame at the thesis's 0.3 mm
  EXPECT_GT(xy_01, 0.33);  // measured 0.39 (78 of 200 draws)
  EXPECT_LT(xy_01, 0.45);
  EXPECT_EQ(xy_003, 0.0);
  EXPECT_EQ(radial_03, 0.0);  // the default model redraws
}

TEST(NoiseModel, RefusedFramesStopTheLoopWithTheReasonAndTheProbeAtRest) {
  config::Scenario s = load("ellipsoid_model_l1_noise");  // B4
  s.world.noise.model = NoiseModel::Xy;
  const SimulationResult r = runScenario(s);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.targets[0].fault.find("self-intersecting"), std::string::npos) << r.targets[0].fault;
  EXPECT_FALSE(std::isfinite(r.targets[0].feature_error_norm));  // no frame measured: null, not 0
  for (const auto& row : r.trace) EXPECT_TRUE(row.velocity.isZero()) << row.status;
}

/// RMS over the last `rows` trace rows of the feature errors (one number) and of the linear velocity.
std::pair<double, double> floorOf(const SimulationResult& r, int rows) {
  double e2 = 0, v2 = 0;
  const int n = static_cast<int>(r.trace.size());
  for (int k = n - rows; k < n; ++k) {
    e2 += r.trace[k].error.squaredNorm();
    v2 += r.trace[k].velocity.head<3>().squaredNorm();
  }
  return {std::sqrt(e2 / rows), std::sqrt(v2 / rows)};
}

TEST(NoiseModel, BelowTheCrossingThresholdBothModelsGiveTheSameFloor) {
  // B4 at 0.03 mm: no frame self-intersects, and the feature floor and velocity noise of the two
  // models agree within 40 % (xy perturbs along the normal by sigma, radial by sigma cos of the
  // angle between the ray and the normal: xy is the noisier).
  config::Scenario radial = load("ellipsoid_model_l1_noise");
  radial.world.noise.contour_std = 3e-5;
  config::Scenario xy = load("ellipsoid_model_l1_noise");
  xy.world.noise.contour_std = 3e-5;
  xy.world.noise.model = NoiseModel::Xy;
  const SimulationResult a = runScenario(radial), b = runScenario(xy);
  ASSERT_TRUE(a.ok) << a.error;
  ASSERT_TRUE(b.ok) << b.error;
  const auto [ea, va] = floorOf(a, 100);
  const auto [eb, vb] = floorOf(b, 100);
  std::printf(
      "[noise] B4 at 0.03 mm, last 100 frames: |e| RMS radial %.3g, xy %.3g; |v| RMS radial %.3g, xy %.3g m/s\n", ea,
      eb, va, vb);
  // Measured (the figures docs/results.md quotes): 1.28e-4 / 1.58e-4 and 1.80e-5 / 2.07e-5 m/s.
  EXPECT_LT(ea, 1.15 * 1.28e-4);
  EXPECT_LT(eb, 1.15 * 1.58e-4);
  EXPECT_LT(va, 1.15 * 1.80e-5);
  EXPECT_LT(vb, 1.15 * 2.07e-5);
  EXPECT_GE(eb, ea);
  EXPECT_LT(eb, 1.4 * ea);
  EXPECT_GE(vb, va);
  EXPECT_LT(vb, 1.4 * va);
}

}  // namespace
}  // namespace sonoservo::sim
