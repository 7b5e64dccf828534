// The thesis's estimator sweeps that are statements over many values rather than one figure
// (SCENARIOS F9, C9: f0 and N_LS; C3: the straight line under growing noise), and X1 without the
// update gate. Each case is a shipped scenario with one key changed; the measured outcome of every
// case is asserted (iterations within max(3, 1 %), as tests/scenarios) and quoted in
// docs/results.md ("Thesis checklist"). Measured 2026-12-24, Release tree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

config::Scenario load(const std::string& name) {
  estimation_sim::registerNormalSources();
  imaging_sim::registerImagingModes();
  return config::loadScenarioFile(std::string(SONOSERVO_SOURCE_DIR) + "/bringup/scenarios/" + name + ".yaml");
}

struct Case {
  const char* label;
  double f0;
  int n_ls;
  int iterations;  ///< measured; 0: stalls (the no-progress fault)
};

void expectCase(const std::string& file, const Case& c) {
  config::Scenario s = load(file);
  estimation::EstimatorParameters& p = s.servo.estimator->estimator;
  p.f0 = c.f0;  // beta0 unset: the thesis's rule 1 / (20 f0)
  ASSERT_FALSE(p.beta0.has_value());
  p.n_ls = c.n_ls;
  s.servo.excitation.iterations = c.n_ls;  // the open loop lasts the start-up
  const SimulationResult r = runScenario(s);
  const TargetResult& t = r.targets.at(0);
  std::printf("[sweep] %s %s: %s after %d iterations, |s - s*| %.3g%s%s\n", file.c_str(), c.label,
              t.converged ? "reached" : "NOT reached", t.iterations, t.feature_error_norm, t.fault.empty() ? "" : ", ",
              t.fault.c_str());
  if (c.iterations > 0) {
    EXPECT_TRUE(t.converged) << c.label;
    EXPECT_NEAR(t.iterations, c.iterations, std::max(3, c.iterations / 100)) << c.label;
  } else {
    EXPECT_FALSE(t.converged) << c.label;
    EXPECT_NE(t.fault.find("no progress"), std::string::npos) << c.label << ": " << t.fault;
  }
}

TEST(EstimatorSweeps, CurvedLineToleratesF0AndNlsButNotAVerySmallF0) {  // F9
  for (const Case& c : {Case{"f0 1e-2", 1e-2, 20, 0}, Case{"f0 1", 1.0, 20, 715}, Case{"f0 1e2", 1e2, 20, 482},
                        Case{"f0 5e3", 5e3, 20, 502}, Case{"f0 1e5", 1e5, 20, 472}, Case{"f0 1e8", 1e8, 20, 501},
                        Case{"N_LS 10", 5e3, 10, 483}, Case{"N_LS 40", 5e3, 40, 487}, Case{"N_LS 60", 5e3, 60, 467}})
    expectCase("ellipsoid_curved_line", c);
}

TEST(EstimatorSweeps, StraightLineToleratesF0AndNls) {  // C9
  for (const Case& c : {Case{"f0 1e-4", 1e-4, 10, 912}, Case{"f0 1e-3", 1e-3, 10, 0}, Case{"f0 1", 1.0, 10, 661},
                        Case{"f0 1e2", 1e2, 10, 461}, Case{"f0 1e8", 1e8, 10, 390}, Case{"N_LS 5", 1e8, 5, 515},
                        Case{"N_LS 20", 1e8, 20, 534}, Case{"N_LS 30", 1e8, 30, 448}})
    expectCase("ellipsoid_straight_line", c);
}

/// RMS of |s - s*| over the last `rows` servo frames.
double floorRms(const SimulationResult& r, int rows) {
  double sum = 0;
  int n = 0;
  for (auto it = r.trace.rbegin(); it != r.trace.rend() && n < rows; ++it)
    if (it->phase == Phase::Servo) {
      sum += it->error.squaredNorm();
      ++n;
    }
  return std::sqrt(sum / std::max(1, n));
}

TEST(EstimatorSweeps, StraightLineStaysBoundedUnderNoiseUpTo1mm) {  // C3
  // The thesis: no convergence above "0.5 cm" (probably mm) of noise, tangents by pixel difference.
  // Here, with central differences as the thesis and with the Fourier tangents of the shipped C2,
  // the error stays on a floor that grows with the noise; no run diverges up to 1 mm. Measured
  // floors (RMS of |s - s*| over the last 200 of 400 servo frames), bounds 1.15x:
  struct Noise {
    double std, central, fourier;
  };
  for (const Noise& n : {Noise{1e-4, 7.49e-4, 1.02e-3}, Noise{3e-4, 1.35e-3, 1.51e-3}, Noise{5e-4, 2.25e-3, 2.70e-3},
                         Noise{7e-4, 8.40e-3, 5.35e-3}, Noise{1e-3, 6.21e-3, 1.02e-2}}) {
    for (const bool fourier : {false, true}) {
      config::Scenario s = load("ellipsoid_straight_line_noise");
      s.world.noise.contour_std = n.std;
      if (!fourier) s.servo.estimator->resampling.tangent_source = estimation::TangentSource::CentralDifference;
      const SimulationResult r = runScenario(s);
      const double floor = floorRms(r, 200);
      std::printf("[sweep] C3 noise %.1f mm, %s tangents: floor %.3g\n", n.std * 1e3, fourier ? "Fourier" : "central",
                  floor);
      EXPECT_TRUE(r.ok) << n.std << ": " << r.error;
      EXPECT_LT(floor, 1.15 * (fourier ? n.fourier : n.central)) << n.std;
    }
  }
}

TEST(EstimatorSweeps, X1WithoutTheUpdateGateLeavesTheAreaOff) {
  // ball_x1 ships with update_min_motion 1e-4 m. Updated every frame (the thesis's rule) the
  // estimator fits the snake's jitter once the probe creeps (gain 0.1), the normals drift 50-70 deg
  // off, and sqrt(a) stays 0.2 mm from s* while xg and yg converge (measured: -2.30e-4 m mean over
  // the last 400 frames, xg / yg 1.5e-5 / -1.4e-6).
  config::Scenario s = load("ball_x1");
  s.servo.estimator->gate.min_motion = 0;
  const SimulationResult r = runScenario(s);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_FALSE(r.targets[0].converged);
  double sqrt_a = 0;
  for (std::size_t k = r.trace.size() - 400; k < r.trace.size(); ++k) sqrt_a += r.trace[k].error[2] / 400;
  std::printf("[sweep] X1 ungated: mean sqrt(a) error over the last 400 frames %.3g m\n", sqrt_a);
  EXPECT_LT(sqrt_a, -2.30e-4 / 1.15);
  EXPECT_GT(sqrt_a, -2.30e-4 * 1.15);
}

}  // namespace
}  // namespace sonoservo::sim
