// Reference figure for BM_FeaturesAndInteraction: ViSP 3.5's vpMomentObject polygon moments to
// order 3 for the same 400-point contour (moments only, no features, no interaction matrix).
#include <benchmark/benchmark.h>
#include <visp3/core/vpMomentObject.h>
#include <visp3/core/vpPoint.h>

#include "contour_fixture.hpp"

static void BM_VispMomentObject(benchmark::State& state) {
  const sonoservo::Contour c = benchContour(static_cast<int>(state.range(0)));
  std::vector<vpPoint> points;
  for (const auto& p : c.points) {
    vpPoint q;
    q.set_x(p.x());
    q.set_y(p.y());
    points.push_back(q);
  }
  points.push_back(points.front());
  for (auto _ : state) {
    vpMomentObject obj(3);
    obj.setType(vpMomentObject::DENSE_POLYGON);
    obj.fromVector(points);
    benchmark::DoNotOptimize(obj.get(0, 0));
  }
}
BENCHMARK(BM_VispMomentObject)->Arg(400)->Unit(benchmark::kMicrosecond);
