// The simulated servo loop end to end (model-based normals).
#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
// The scenario types live in the configuration library.
using config::Scenario;
using config::scenarioFromYaml;
namespace {

const char* kEllipsoid = R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04]}
probe: {start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]}
targets: [{pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]}]
features: [xg, yg, alpha, sqrt_a, FIFTH]
control: {gain: 0.7, period: 0.04, max_iterations: 800, tolerance: 1.0e-6}
)";

Scenario ellipsoidScenario(const std::string& fifth) {
  std::string text = kEllipsoid;
  text.replace(text.find("FIFTH"), 5, fifth);
  return scenarioFromYaml(YAML::Load(text));
}

class ModelBasedEllipsoid : public ::testing::TestWithParam<std::string> {};

TEST_P(ModelBasedEllipsoid, ErrorDecaysAtTheIdealRate) {
  const Scenario s = ellipsoidScenario(GetParam());
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.ok) << r.error;
  const auto& t = r.targets.at(0);
  // Every component decays like (1 - gain T)^k (METHOD 13.6: ratio 0.97197 against 0.972).
  const double ideal = 1 - s.servo.control.law.gain * s.servo.control.period;
  const double e0 = r.trace.front().error.norm();
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    const double ratio = r.trace[k].error.norm() / r.trace[k - 1].error.norm();
    EXPECT_NEAR(ratio, ideal, 2e-3) << "iteration " << k;
  }
  const double ideal_iterations = std::log(s.servo.control.tolerance / e0) / std::log(ideal);
  EXPECT_NEAR(t.iterations, ideal_iterations, 0.02 * ideal_iterations);
  EXPECT_LT(t.feature_error_norm, s.servo.control.tolerance);
}

INSTANTIATE_TEST_SUITE_P(FeatureSets, ModelBasedEllipsoid, ::testing::Values("l1", "l1_over_sqrt_a", "phi1"));

TEST(ModelBasedUnion, SixFeaturesRecoverThePose) {
  const char* text = R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.012, 0.02, 0.03]}
    - {type: sphere, radius: 0.009, pose: [0.009, 0.008, 0.002, 0, 0, 0]}
    - {type: ellipsoid, semi_axes: [0.006, 0.004, 0.012], pose: [-0.01, -0.012, 0.0, 0.3, 0, 0]}
probe: {start_pose: [-0.002, 0.003, -0.002, -0.08, 0.1, 0.0]}
targets: [{pose: [0.001, 0.001, 0.0, 0.0, 0.05, -0.05]}]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
control: {gain: 0.7, period: 0.04, max_iterations: 1500, tolerance: 1.0e-9}
)";
  const SimulationResult r = runScenario(scenarioFromYaml(YAML::Load(text)));
  ASSERT_TRUE(r.ok) << r.error << (r.targets.empty() ? "" : r.targets[0].fault);
  EXPECT_LT(r.targets[0].position_error, 1e-5);
  EXPECT_LT(r.targets[0].rotation_error, 1e-3);
}

TEST(ModelBasedEllipsoid, NoisyContoursStillConvergeToANoiseFloor) {
  Scenario s = ellipsoidScenario("l1");
  s.world.noise.contour_std = 3e-4;  // 0.3 mm (B4)
  s.world.noise.seed = 5;
  s.servo.control.tolerance = 1e-4;
  s.servo.control.max_iterations = 600;
  const SimulationResult r = runScenario(s);
  ASSERT_FALSE(r.trace.empty());
  // Bounded: never a huge command, and the error ends two orders of magnitude below its start.
  for (const auto& row : r.trace)
    EXPECT_LT(row.velocity.head<3>().norm(), s.servo.control.law.max_linear_velocity + 1e-12);
  EXPECT_LT(r.trace.back().error.norm(), 0.01 * r.trace.front().error.norm());
}

// A sensor that loses the section after a few frames: the loop must hold the probe still.
class FlakySensor : public SectionSensor {
 public:
  FlakySensor(const phantom::Phantom& p, int good_frames)
      : inner_(p, 400, config::NoiseSettings{}), left_(good_frames) {}
  std::vector<Contour> observe(const Pose& pose) override {
    if (left_-- <= 0) throw SectionLost("segmentation lost the section");
    return inner_.observe(pose);
  }

 private:
  SlicerSensor inner_;
  int left_;
};

TEST(ServoLoopSafety, LostSectionHoldsStillThenReportsTheFault) {
  const Scenario s = ellipsoidScenario("l1");
  Perception p = makeDefaultPerception(s);
  p.sensor = std::make_unique<FlakySensor>(s.world.phantom, 10);
  const SimulationResult r = runScenario(s, p);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_NE(r.targets[0].fault.find("lost the section"), std::string::npos);
  int still = 0;
  for (const auto& row : r.trace)
    if (row.status.rfind("fault", 0) == 0) {
      EXPECT_TRUE(row.velocity.isZero());
      ++still;
    }
  EXPECT_GE(still, 25);
  // The pose did not move during the fault frames.
  EXPECT_EQ(r.trace.back().pose, r.trace[r.trace.size() - 2].pose);
}

TEST(ServoLoopSafety, StartPoseMissingThePhantomIsAnError) {
  Scenario s = ellipsoidScenario("l1");
  s.world.start_pose = Pose::fromVector(Vector6d((Vector6d() << 0, 0, 0.5, 0, 0, 0).finished()));
  const SimulationResult r = runScenario(s);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("start pose"), std::string::npos);
}

}  // namespace
}  // namespace sonoservo::sim
