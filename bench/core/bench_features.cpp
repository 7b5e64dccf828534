// BM_FeaturesAndInteraction/400: moments to order 3, all features and the 6x6 interaction matrix
// of the six-feature set for a 400-point contour with normals (what one servo frame computes).
#include <benchmark/benchmark.h>

#include "contour_fixture.hpp"
#include "sonoservo/core/control_law.hpp"
#include "sonoservo/core/feature_set.hpp"

using namespace sonoservo;

static void BM_FeaturesAndInteraction(benchmark::State& state) {
  const Contour c = benchContour(static_cast<int>(state.range(0)));
  const FeatureSet set({Feature::Xg, Feature::Yg, Feature::Alpha, Feature::SqrtA, Feature::L1, Feature::Phi2});
  for (auto _ : state) {
    const SectionFeatures f = computeSectionFeatures(c);
    Eigen::VectorXd s = set.value({f});
    Eigen::MatrixXd L = set.interaction({f});
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(L.data());
  }
}
BENCHMARK(BM_FeaturesAndInteraction)->Arg(400)->Arg(1000)->Unit(benchmark::kMicrosecond);

static void BM_PolygonMoments(benchmark::State& state) {
  const Contour c = benchContour(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(polygonMoments(c.points));
}
BENCHMARK(BM_PolygonMoments)->Arg(400)->Unit(benchmark::kMicrosecond);

static void BM_ContourValidation(benchmark::State& state) {
  const Contour c = benchContour(static_cast<int>(state.range(0)));
  for (auto _ : state) validateContour(c);
}
BENCHMARK(BM_ContourValidation)->Arg(400)->Unit(benchmark::kMicrosecond);

static void BM_ControlLaw6x6(benchmark::State& state) {
  const Contour c = benchContour(400);
  const FeatureSet set({Feature::Xg, Feature::Yg, Feature::Alpha, Feature::SqrtA, Feature::L1, Feature::Phi2});
  const SectionFeatures f = computeSectionFeatures(c);
  const Eigen::MatrixXd L = set.interaction({f});
  const Eigen::VectorXd e = Eigen::VectorXd::Constant(6, 1e-3);
  const ControlLaw law;
  for (auto _ : state) benchmark::DoNotOptimize(law.compute(L, e));
}
BENCHMARK(BM_ControlLaw6x6)->Unit(benchmark::kMicrosecond);
