// Cost of one estimator update of all L = 400 contour points (issue #3 target: curved line
// <= 100 us on one core), plus the SLS start-up phase and the whole per-frame pipeline.
#include <benchmark/benchmark.h>

#include "../../tests/estimation/ellipsoid_section.hpp"
#include "sonoservo/estimation/model_free_normals.hpp"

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
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
