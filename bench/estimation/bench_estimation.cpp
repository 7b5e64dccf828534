// Cost of one estimator update of all L = 400 contour points (issue #3 target: curved line
// <= 100 us on one core), plus the SLS start-up phase and the whole per-frame pipeline.
#include <benchmark/benchmark.h>

#include "../../tests/estimation/ellipsoid_section.hpp"
#include "sonoservo/core/control_law.hpp"
#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/estimation/model_free_normals.hpp"
#include "sonoservo/pipeline/section_normals.hpp"

namespace {

using namespace sonoservo;
using namespace sonoservo::estimation;

constexpr int kPoints = 400;

// Pre-computed frames of the ellipsoid crossing, so that only the estimator is timed.
const std::vector<EstimationFrame>& ellipsoidFrames() {
  static const std::vector<EstimationFrame> frames = [] {
    std::vector<EstimationFrame> out;
    const testing::Ellipsoid ellipsoid;
    InitialFrame initial;
    Pose pose = testing::ellipsoidStartPose();
    for (int k = 0; k < 120; ++k) {
      const ResampledContour r = resampleContour(ellipsoid.section(pose, 517), {});
      const Pose i_T_s = initial.initialTProbe(pose);
      EstimationFrame frame;
      frame.points_initial = imagePointsInInitialFrame(r.points, i_T_s);
      frame.image_tangents.resize(2, kPoints);
      for (int i = 0; i < kPoints; ++i) frame.image_tangents.col(i) = r.tangents[i];
      frame.probe_R_initial = i_T_s.rotation.transpose();
      out.push_back(frame);
      pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), 0.04);
    }
    return out;
  }();
  return frames;
}

void estimatorUpdate(benchmark::State& state, Method method, StartUp start_up) {
  EstimatorParameters p = EstimatorParameters::defaultsFor(method);
  p.start_up = start_up;
  auto estimator = makeNormalEstimator(method, p, kPoints);
  const auto& frames = ellipsoidFrames();
  std::size_t k = 0;
  for (; k < static_cast<std::size_t>(p.n_ls); ++k) estimator->update(frames[k]);  // past the start-up
  for (auto _ : state) {
    estimator->update(frames[k]);
    benchmark::DoNotOptimize(estimator->normals().data());
    if (++k == frames.size()) k = static_cast<std::size_t>(p.n_ls);
  }
}

void pipelineUpdate(benchmark::State& state, Method method) {
  ModelFreeNormals pipeline(ModelFreeConfig::defaultsFor(method));
  const testing::Ellipsoid ellipsoid;
  std::vector<std::pair<Contour, Pose>> inputs;
  Pose pose = testing::ellipsoidStartPose();
  for (int k = 0; k < 120; ++k) {
    inputs.emplace_back(ellipsoid.section(pose, 517), pose);
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), 0.04);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pipeline.update(inputs[k].first, inputs[k].second));
    if (++k == inputs.size()) {  // restart the crossing: a jump back would be (rightly) a fault
      k = 0;
      pipeline.reset();
    }
  }
}

// Issue #13's budget (<= 2 ms on one core): the servo's whole per-frame work for two sections of
// 400 points, model-free: both sections' normals (one estimator each), 2 x S5 = 10 features and
// their 10 x 6 L, the control law. The second section is the first one 30 mm further along x (its
// own estimator, the same odometry). Segmentation and imaging are not included (bench_imaging).
void twoSectionFrame(benchmark::State& state) {
  pipeline::SectionNormals normals(ModelFreeConfig::defaultsFor(Method::CurvedLine), 2);
  const FeatureSet set = FeatureSet::fromNames({"xg", "yg", "alpha", "sqrt_a", "l1"}, 2);
  const ControlLaw law;
  const testing::Ellipsoid ellipsoid;
  std::vector<std::pair<std::array<Contour, 2>, Pose>> inputs;
  Pose pose = testing::ellipsoidStartPose();
  for (int k = 0; k < 120; ++k) {
    Contour a = ellipsoid.section(pose, 517), b = a;
    for (auto& p : b.points) p.x() += 0.03;
    inputs.push_back({{a, b}, pose});
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), 0.04);
  }
  const Eigen::VectorXd s_star = Eigen::VectorXd::Zero(10);
  std::size_t k = 0;
  for (auto _ : state) {
    std::vector<SectionFeatures> features;
    for (std::uint32_t id = 0; id < 2; ++id) {
      const pipeline::SectionEstimate e = normals.update(id, inputs[k].first[id], inputs[k].second);
      if (e.hasNormals()) features.push_back(computeSectionFeatures(e.contour));
    }
    if (features.size() == 2) {
      const Eigen::VectorXd error = set.error(set.value(features), s_star);
      benchmark::DoNotOptimize(law.compute(set.interaction(features), error).velocity.data());
    }
    if (++k == inputs.size()) {
      k = 0;
      normals.reset();
    }
  }
}

void resample(benchmark::State& state) {
  const testing::Ellipsoid ellipsoid;
  const Contour contour = ellipsoid.section(testing::ellipsoidStartPose(), 517);
  for (auto _ : state) benchmark::DoNotOptimize(resampleContour(contour, {}));
}

const bool registered = [] {
  for (Method m : {Method::StraightLine, Method::CurvedLine, Method::Quadric, Method::Kalman}) {
    const std::string name = methodName(m);
    benchmark::RegisterBenchmark(("BM_EstimatorUpdate/" + name + "/400").c_str(), estimatorUpdate, m,
                                 StartUp::SlsThenRecursive)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_EstimatorUpdateSlsOnly/" + name + "/400").c_str(), estimatorUpdate, m,
                                 StartUp::SlsOnly)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_ModelFreePipeline/" + name + "/400").c_str(), pipelineUpdate, m)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("BM_ResampleContour/517_to_400", resample)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_TwoSectionFrame/curved_line/2x400", twoSectionFrame)->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
