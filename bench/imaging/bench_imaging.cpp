// Imaging speed (issue 5 targets, one core): B-mode frame <= 10 ms, snake tracking <= 5 ms at 640x480.
#include <benchmark/benchmark.h>

#include "snake_scenes.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/hardware/simulated/bmode_imager.hpp"
#include "sonoservo/hardware/simulated/volume_imager.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/polar_snake.hpp"
#include "sonoservo/imaging/volume_generators.hpp"
#ifdef HAVE_SONOSERVO_STEADY_ALLOCATOR
#include <sonoservo/runtime/steady_allocator.hpp>
#endif

namespace {

using namespace sonoservo;
using namespace sonoservo::imaging;

ImageGeometry geometryOf(const benchmark::State& state) {
  ImageGeometry g;
  g.width_px = static_cast<int>(state.range(0));
  g.height_px = static_cast<int>(state.range(1));
  g.origin = Eigen::Vector2d(-0.5 * g.width_px * g.spacing_x, 0.0);
  return g;
}

void BM_RenderBMode(benchmark::State& state) {
  hardware::simulated::BModeImager probe(testing::sceneEllipsoid().field(), geometryOf(state));
  std::uint64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(probe.image(testing::sceneProbe(static_cast<int>(frame % 20)), frame));
    ++frame;
  }
}
BENCHMARK(BM_RenderBMode)->Name("BM_RenderBMode/640x480")->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_RenderBModeFrameNoise(benchmark::State& state) {
  BModeParameters p;
  p.frame_noise = 0.3;
  hardware::simulated::BModeImager probe(testing::sceneEllipsoid().field(), geometryOf(state), p);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(probe.image(testing::sceneProbe(static_cast<int>(frame % 20)), frame));
    ++frame;
  }
}
BENCHMARK(BM_RenderBModeFrameNoise)
    ->Name("BM_RenderBModeFrameNoise/640x480")
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond);

void BM_RenderBinary(benchmark::State& state) {
  hardware::simulated::BinaryImager probe(testing::sceneEllipsoid().field(), geometryOf(state));
  std::uint64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(probe.image(testing::sceneProbe(static_cast<int>(frame % 20)), frame));
    ++frame;
  }
}
BENCHMARK(BM_RenderBinary)->Name("BM_RenderBinary/640x480")->Args({640, 480})->Unit(benchmark::kMillisecond);

// The same with 3 px edge ramps (the graph's probe for exact-contour scenarios).
void BM_RenderBinaryEdgeRamp(benchmark::State& state) {
  hardware::simulated::BinaryImagerOptions options;
  options.edge_px = 3.0;
  hardware::simulated::BinaryImager probe(testing::sceneEllipsoid().field(), geometryOf(state), options);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(probe.image(testing::sceneProbe(static_cast<int>(frame % 20)), frame));
    ++frame;
  }
}
BENCHMARK(BM_RenderBinaryEdgeRamp)
    ->Name("BM_RenderBinaryEdgeRamp/640x480")
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond);

void BM_SnakeTrack(benchmark::State& state) {
  const ImageGeometry g = geometryOf(state);
  hardware::simulated::BModeImager probe(testing::sceneEllipsoid().field(), g);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 20; ++i) frames.push_back(probe.image(testing::sceneProbe(i), i));
  PolarSnake snake(g);
  snake.initialiseFromSeed(frames[0], testing::sectionOf(testing::sceneEllipsoid(), testing::sceneProbe(0)).centre);
  std::size_t i = 1, lost = 0;
  for (auto _ : state) {
    // Forth and back along the recorded motion so consecutive frames stay neighbours.
    const std::size_t k = i % 38 < 19 ? i % 38 + 1 : 37 - i % 38;
    const auto result = snake.track(frames[k]);
    lost += result.tracking() ? 0 : 1;
    ++i;
  }
  state.counters["lost"] = static_cast<double>(lost);
}
BENCHMARK(BM_SnakeTrack)->Name("BM_SnakeTrack/640x480")->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_SegmentBinary(benchmark::State& state) {
  const ImageGeometry g = geometryOf(state);
  hardware::simulated::BinaryImager probe(testing::sceneEllipsoid().field(), g);
  const cv::Mat image = probe.image(testing::sceneProbe(0), 0);
  for (auto _ : state) benchmark::DoNotOptimize(segmentBinaryImage(image, g));
}
BENCHMARK(BM_SegmentBinary)->Name("BM_SegmentBinary/640x480")->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_ResliceVolume(benchmark::State& state) {
  VolumeBox box;
  box.spacing = 0.4e-3;
  auto labels = std::make_shared<Volume>(makeLabelVolume(*makeAsymmetricField(), box));
  hardware::simulated::VolumeImagerOptions options;
  options.rendering = hardware::simulated::VolumeRendering::LabelsBinary;
  hardware::simulated::VolumeImager probe(labels, geometryOf(state), options);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(probe.image(testing::sceneProbe(static_cast<int>(frame % 20)), frame));
    ++frame;
  }
}
BENCHMARK(BM_ResliceVolume)->Name("BM_ResliceVolume/640x480")->Args({640, 480})->Unit(benchmark::kMillisecond);

}  // namespace

// The malloc settings of the containers and of `sonoservo` (SONOSERVO_DEFAULT_MALLOC=1: glibc's
// defaults, under which a 640x480 render or segmentation page-faults its buffers every frame).
int main(int argc, char** argv) {
#ifdef HAVE_SONOSERVO_STEADY_ALLOCATOR
  sonoservo::runtime::useSteadyAllocator();
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
