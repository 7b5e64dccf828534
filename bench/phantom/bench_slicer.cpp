// Slicing cost: one ellipsoid section (the servo loop's every-frame call), fixed polar centre
// (finite-difference tests), a two-sphere union, and the non-star-shaped grid fallback.
#include <benchmark/benchmark.h>

#include <numbers>

#include "sonoservo/phantom/slicer.hpp"

namespace {

using namespace sonoservo;
using namespace sonoservo::phantom;

Pose poseOf(double x, double y, double z, double tux, double tuy, double tuz) {
  return Pose::fromVector((Vector6d() << x, y, z, tux, tuy, tuz).finished());
}

Phantom ellipsoidPhantom() {
  Phantom phantom;
  phantom.add(makeEllipsoid({0.01, 0.025, 0.04}, poseOf(0, 0, 0, 0.5, 0.3, -0.4)));
  return phantom;
}

const Pose kProbe = poseOf(0.001, -0.002, 0.0045, 0.1, 0.2, 0.05);

void BM_SliceEllipsoid(benchmark::State& state) {
  const Phantom phantom = ellipsoidPhantom();
  const SliceOptions options{.points = static_cast<int>(state.range(0))};
  for (auto _ : state) benchmark::DoNotOptimize(slice(phantom, kProbe, options));
}
BENCHMARK(BM_SliceEllipsoid)->Arg(50)->Arg(400)->Arg(1600)->Unit(benchmark::kMicrosecond);

void BM_SliceEllipsoidFixedCentre(benchmark::State& state) {
  const Phantom phantom = ellipsoidPhantom();
  const SliceOptions options{.points = static_cast<int>(state.range(0)), .polar_centre = Eigen::Vector2d(0.0, 0.0)};
  for (auto _ : state) benchmark::DoNotOptimize(slice(phantom, kProbe, options));
}
BENCHMARK(BM_SliceEllipsoidFixedCentre)->Arg(400)->Unit(benchmark::kMicrosecond);

void BM_SliceTwoSphereUnion(benchmark::State& state) {
  Phantom phantom;
  phantom.add(makeSphere(0.015, poseOf(-0.01, 0, 0.001, 0, 0, 0)));
  phantom.add(makeSphere(0.012, poseOf(0.012, 0.003, -0.002, 0, 0, 0)));
  const SliceOptions options{.points = static_cast<int>(state.range(0))};
  for (auto _ : state) benchmark::DoNotOptimize(slice(phantom, Pose::identity(), options));
}
BENCHMARK(BM_SliceTwoSphereUnion)->Arg(400)->Unit(benchmark::kMicrosecond);

void BM_SliceNonStarShapedFallback(benchmark::State& state) {
  constexpr double kPi = std::numbers::pi;
  Phantom phantom;
  phantom.add(makeCylinder(0.005, 0.03, poseOf(0, 0, 0, 0, kPi / 2, 0)));
  phantom.add(makeCylinder(0.005, 0.025, poseOf(-0.025, 0.025, 0, kPi / 2, 0, 0)));
  phantom.add(makeCylinder(0.005, 0.025, poseOf(0.025, 0.025, 0, kPi / 2, 0, 0)));
  const SliceOptions options{.points = static_cast<int>(state.range(0))};
  for (auto _ : state) benchmark::DoNotOptimize(slice(phantom, Pose::identity(), options));
}
BENCHMARK(BM_SliceNonStarShapedFallback)->Arg(400)->Unit(benchmark::kMicrosecond);

}  // namespace
