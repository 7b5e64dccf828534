// Each estimator on the ellipsoid (0.01, 0.025, 0.04) m crossed by a probe moving at constant
// velocity with rotation (SCENARIOS 1b, METHOD 9.9), through the full pipeline; truth from the
// closed-form section (METHOD 7.1) at the returned points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "ellipsoid_section.hpp"
#include "sonoservo/estimation/model_free_normals.hpp"

namespace sonoservo::estimation {
namespace {

using testing::angleBetween;
using testing::Ellipsoid;
using testing::quantile;

constexpr int kFrames = 150;

struct RunResult {
  double median_deg = 0, p90_deg = 0;
  bool all_usable_after_warmup = true;
  std::vector<double> errors_deg;  ///< per contour index, the last frame
};

RunResult crossEllipsoid(const ModelFreeConfig& config, int frames, double noise, int input_points = 517) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline(config);
  std::mt19937 rng(7);
  Pose pose = testing::ellipsoidStartPose();
  RunResult out;
  for (int k = 0; k < frames; ++k) {
    const Contour contour = ellipsoid.section(pose, input_points, 0.37 + 0.01 * k, true, noise, &rng);
    const ModelFreeResult result = pipeline.update(contour, pose);
    if (k >= config.estimator.n_ls && !result.status.usable()) out.all_usable_after_warmup = false;
    if (k == frames - 1) {
      std::vector<double> errors;
      for (std::size_t i = 0; i < result.points.size(); ++i)
        errors.push_back(angleBetween(result.normals[i], ellipsoid.normalAt(pose, result.points[i])) * 180.0 / M_PI);
      out.errors_deg = errors;
      out.median_deg = quantile(errors, 0.5);
      out.p90_deg = quantile(errors, 0.9);
    }
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), 0.04);
  }
  return out;
}

ModelFreeConfig configFor(Method method, bool noisy) {
  ModelFreeConfig config = ModelFreeConfig::defaultsFor(method);
  if (noisy) {  // METHOD 12.2: regularise the contour before taking tangents
    config.resampling.tangent_source = TangentSource::FourierSmoothed;
    config.resampling.smooth_points = true;
    config.resampling.fourier_harmonics = 8;
    // A slower random walk under noise, as the thesis retunes beta and f0 for its noisy runs (F2).
    config.estimator.kalman_process_sigma = 0.05;
  }
  return config;
}

void report(const char* name, const RunResult& r) {
  std::printf("[ellipsoid] %-22s after %d frames: median %.3f deg, p90 %.3f deg\n", name, kFrames, r.median_deg,
              r.p90_deg);
}

// Bounds measured with this implementation (fixed seed) plus a margin; thesis tunings of
// SCENARIOS F1/C1/C10 and 0.4 mm noise (SCENARIOS F2, C2, C11).
TEST(EllipsoidCrossing, NoiseFreeAllMethodsConvergeCurveBest) {
  const RunResult curve = crossEllipsoid(configFor(Method::CurvedLine, false), kFrames, 0.0);
  const RunResult line = crossEllipsoid(configFor(Method::StraightLine, false), kFrames, 0.0);
  const RunResult quadric = crossEllipsoid(configFor(Method::Quadric, false), kFrames, 0.0);
  const RunResult kalman = crossEllipsoid(configFor(Method::Kalman, false), kFrames, 0.0);
  report("curved_line clean", curve);
  report("straight_line clean", line);
  report("quadric clean", quadric);
  report("kalman clean", kalman);
  for (const RunResult* r : {&curve, &line, &quadric, &kalman}) EXPECT_TRUE(r->all_usable_after_warmup);
  // docs/results.md "Kalman estimator" table, measured 2026-12-16 (median / p90): curve 0.010 / 0.191, line
  // 0.810 / 3.174, quadric 0.691 / 3.319, Kalman 0.061 / 0.442 deg; bounds 1.25x (fixed seed).
  EXPECT_LT(curve.median_deg, 0.013);
  EXPECT_LT(curve.p90_deg, 0.24);
  EXPECT_LT(line.median_deg, 1.0);
  EXPECT_LT(line.p90_deg, 4.0);
  EXPECT_LT(quadric.median_deg, 0.87);
  EXPECT_LT(quadric.p90_deg, 4.2);
  EXPECT_LT(kalman.median_deg, 0.077);
  EXPECT_LT(kalman.p90_deg, 0.55);
  // Thesis ranking (4.5): the curved line is the best of the three.
  EXPECT_LT(curve.median_deg, line.median_deg);
  EXPECT_LT(curve.median_deg, quadric.median_deg);
}

TEST(EllipsoidCrossing, CurvedLineIsAccurateRightAfterSlsStartUp) {
  const ModelFreeConfig config = configFor(Method::CurvedLine, false);
  const RunResult r = crossEllipsoid(config, config.estimator.n_ls + 1, 0.0);
  EXPECT_LT(r.median_deg, 0.1);
  EXPECT_LT(r.p90_deg, 0.5);
}

TEST(EllipsoidCrossing, NoisyContoursStayWithinBounds) {
  const RunResult curve = crossEllipsoid(configFor(Method::CurvedLine, true), kFrames, 4e-4);
  const RunResult line = crossEllipsoid(configFor(Method::StraightLine, true), kFrames, 4e-4);
  const RunResult quadric = crossEllipsoid(configFor(Method::Quadric, true), kFrames, 4e-4);
  const RunResult kalman = crossEllipsoid(configFor(Method::Kalman, true), kFrames, 4e-4);
  report("curved_line noisy", curve);
  report("straight_line noisy", line);
  report("quadric noisy", quadric);
  report("kalman noisy", kalman);
  for (const RunResult* r : {&curve, &line, &quadric, &kalman}) EXPECT_TRUE(r->all_usable_after_warmup);
  // docs/results.md table, 0.4 mm noise, measured 2026-12-16 (median / p90): curve 5.241 / 12.659, line
  // 3.080 / 6.079, quadric 8.087 / 15.740, Kalman 4.183 / 7.680 deg; bounds 1.25x (fixed seed).
  EXPECT_LT(curve.median_deg, 6.6);
  EXPECT_LT(curve.p90_deg, 15.8);
  EXPECT_LT(line.median_deg, 3.85);
  EXPECT_LT(line.p90_deg, 7.6);
  EXPECT_LT(quadric.median_deg, 10.1);
  EXPECT_LT(quadric.p90_deg, 19.7);
  EXPECT_LT(kalman.median_deg, 5.2);
  EXPECT_LT(kalman.p90_deg, 9.6);
  // Thesis (C11, 4.5): the quadric is the least robust to noise.
  EXPECT_GT(quadric.median_deg, line.median_deg);
  EXPECT_GT(quadric.median_deg, kalman.median_deg);
}

TEST(EllipsoidCrossing, SlsOnlyVariantsReproduceThesisRanking) {
  // SCENARIOS N1/N2: without noise the line's SLS-only (beta 0.5) beats SLS->RLS ...
  ModelFreeConfig line_sls = configFor(Method::StraightLine, false);
  line_sls.estimator.start_up = StartUp::SlsOnly;
  line_sls.estimator.beta = 0.5;
  const RunResult line_sls_clean = crossEllipsoid(line_sls, kFrames, 0.0);
  const RunResult line_rls_clean = crossEllipsoid(configFor(Method::StraightLine, false), kFrames, 0.0);
  report("straight_line SLS clean", line_sls_clean);
  EXPECT_LT(line_sls_clean.median_deg, 0.2);
  EXPECT_LT(line_sls_clean.median_deg, line_rls_clean.median_deg);
  // ... N3/N4: with noise the ranking reverses: SLS-only fails, SLS->RLS works.
  ModelFreeConfig line_sls_noisy = configFor(Method::StraightLine, true);
  line_sls_noisy.estimator.start_up = StartUp::SlsOnly;
  line_sls_noisy.estimator.beta = 0.5;
  const RunResult sls_noisy = crossEllipsoid(line_sls_noisy, kFrames, 4e-4);
  const RunResult rls_noisy = crossEllipsoid(configFor(Method::StraightLine, true), kFrames, 4e-4);
  report("straight_line SLS noisy", sls_noisy);
  EXPECT_GT(sls_noisy.median_deg, 10.0);
  EXPECT_GT(sls_noisy.median_deg, 3.0 * rls_noisy.median_deg);
  // N6: the curve's SLS-only is good without noise.
  ModelFreeConfig curve_sls = configFor(Method::CurvedLine, false);
  curve_sls.estimator.start_up = StartUp::SlsOnly;
  EXPECT_LT(crossEllipsoid(curve_sls, kFrames, 0.0).median_deg, 0.1);
}

/// Runs of neighbouring contour indices (cyclic) whose error exceeds `threshold_deg`: the
/// thesis's "folds" of the straight line (N1), error peaks where the tangent nears the image plane.
int errorPeaks(const std::vector<double>& errors, double threshold_deg) {
  const std::size_t n = errors.size();
  int peaks = 0;
  for (std::size_t i = 0; i < n; ++i) peaks += errors[i] > threshold_deg && !(errors[(i + n - 1) % n] > threshold_deg);
  return peaks;
}

// SCENARIOS N1-N12 (thesis 4.4.4, Figs 4.15-4.20): each estimator with the thesis's per-run tuning,
// start-up mode and noise (0.3 mm). The table in docs/results.md ("Normal estimation, N1-N12");
// measured 2026-12-24 (fixed seed), bounds 1.25x of the measured median and p90.
struct NormalRun {
  const char* id;
  Method method;
  bool sls_only;
  double noise, beta, f0;
  double median, p90;  ///< measured, deg
};

RunResult runN(const NormalRun& r) {
  ModelFreeConfig c = configFor(r.method, r.noise > 0);
  c.estimator.start_up = r.sls_only ? StartUp::SlsOnly : StartUp::SlsThenRecursive;
  c.estimator.beta = r.beta;
  c.estimator.f0 = r.f0;
  c.estimator.beta0.reset();  // 1 / (20 f0)
  const RunResult out = crossEllipsoid(c, kFrames, r.noise);
  std::printf("[ellipsoid] %-3s median %.3f deg, p90 %.3f deg, peaks above 2 / 5 deg %d / %d\n", r.id, out.median_deg,
              out.p90_deg, errorPeaks(out.errors_deg, 2.0), errorPeaks(out.errors_deg, 5.0));
  if (std::getenv("SONOSERVO_PRINT_ERRORS"))
    for (std::size_t i = 0; i < out.errors_deg.size(); ++i) std::printf("%zu %.3f\n", i, out.errors_deg[i]);
  EXPECT_LT(out.median_deg, 1.25 * r.median) << r.id;
  EXPECT_LT(out.p90_deg, 1.25 * r.p90) << r.id;
  EXPECT_GT(out.median_deg, r.median / 1.25) << r.id;
  return out;
}

TEST(EllipsoidCrossing, ThesisNormalEstimationRunsN1ToN12) {
  const Method L = Method::StraightLine, C = Method::CurvedLine, Q = Method::Quadric;
  const std::vector<NormalRun> runs = {
      {"N1", L, false, 0.0, 0.95, 1e8, 0.810, 3.174},   {"N2", L, true, 0.0, 0.5, 1e8, 0.050, 0.239},
      {"N3", L, false, 3e-4, 0.95, 1e8, 2.912, 5.197},  {"N4", L, true, 3e-4, 0.5, 1e8, 18.675, 47.814},
      {"N5", C, false, 0.0, 0.9, 5e3, 0.010, 0.191},    {"N6", C, true, 0.0, 0.9, 5e3, 0.007, 0.104},
      {"N7", C, false, 3e-4, 0.95, 1e2, 3.989, 25.659}, {"N8", C, true, 3e-4, 0.95, 1e2, 10.290, 32.990},
      {"N9", Q, false, 0.0, 0.5, 1e8, 0.052, 0.715},    {"N10", Q, true, 0.0, 1.0, 1e2, 0.160, 0.811},
      {"N11", Q, false, 3e-4, 1.0, 1e2, 6.684, 13.649}, {"N12", Q, true, 3e-4, 1.0, 1e2, 7.236, 13.950}};
  std::map<std::string, RunResult> r;
  for (const NormalRun& run : runs) r[run.id] = runN(run);
  auto median = [&](const char* id) { return r.at(id).median_deg; };
  // Reproduced: the straight line's two folds (N1: two runs of indices above 2 deg, the larger to
  // 9.8 deg), SLS-only better without noise (N2 < N1) and failing with it (N4 > 3 x N3); the curve's
  // SLS-only slightly better without noise (N6 < N5); the quadric's SLS->RLS better than its SLS-only
  // (N9 < N10) and both noisy quadric runs the worst of their kind (N11, N12 above N3 and N7).
  EXPECT_EQ(errorPeaks(r.at("N1").errors_deg, 2.0), 2);
  const auto& n1 = r.at("N1").errors_deg;
  EXPECT_NEAR(*std::max_element(n1.begin(), n1.end()), 9.79, 0.5);  // measured 9.789 deg, the larger fold
  EXPECT_LT(median("N2"), median("N1") / 5);
  EXPECT_GT(median("N4"), 3 * median("N3"));
  EXPECT_LT(median("N6"), median("N5"));
  EXPECT_LT(median("N9"), median("N10"));
  for (const char* q : {"N11", "N12"}) {
    EXPECT_GT(median(q), median("N3"));
    EXPECT_GT(median(q), median("N7"));
  }
  // Differs from the thesis (docs/results.md): under 0.3 mm of noise the curve is worse than the line
  // (N7 > N3), and its SLS-only worse than its SLS->RLS (N8 > N7; the thesis: slightly better).
  EXPECT_GT(median("N7"), median("N3"));
  EXPECT_GT(median("N8"), median("N7"));
}

TEST(EllipsoidCrossing, RawCentralDifferenceTangentsFailUnderNoise) {
  // METHOD 12.2: without regularising the contour, s_di is mostly noise at 0.4 mm.
  const RunResult raw = crossEllipsoid(configFor(Method::CurvedLine, false), kFrames, 4e-4);
  const RunResult smoothed = crossEllipsoid(configFor(Method::CurvedLine, true), kFrames, 4e-4);
  EXPECT_GT(raw.median_deg, 3.0 * smoothed.median_deg);
}

}  // namespace
}  // namespace sonoservo::estimation
