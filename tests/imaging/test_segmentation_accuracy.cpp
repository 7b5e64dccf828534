// Segmentation accuracy against the exact section (METHOD 7.1) for several speckle / contrast
// levels, printed as the table of docs/results.md (issue 5 acceptance). Each level asserts its own bounds.
#include <gtest/gtest.h>

#include <cstdio>

#include "snake_scenes.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/polar_snake.hpp"

namespace sonoservo::imaging {
namespace {

using testing::compare;
using testing::sceneEllipsoid;
using testing::sceneProbe;
using testing::sectionOf;

struct Level {
  const char* name;
  double inside_echogenicity;
  std::optional<double> rim;
  double frame_noise;
  double bound_mean_mm, bound_max_mm, bound_area_percent;
};

struct Score {
  double mean_mm = 0, max_mm = 0, area_percent = 0;
  int frames = 0;
  void add(const testing::ContourError& e) {
    mean_mm += 1e3 * e.mean;
    max_mm = std::max(max_mm, 1e3 * e.max);
    area_percent = std::max(area_percent, 100.0 * std::abs(e.area_error));
    ++frames;
  }
};

constexpr int kFrames = 12;

/// Snake initialised from a seed 2 mm off the centre, then tracked over a slow probe motion; every
/// tracked frame is scored against the exact section at its pose.
Score trackAndScore(hardware::simulated::Imager& probe) {
  const ImageGeometry g = probe.geometry();
  PolarSnake snake(g);
  Score score;
  const auto truth0 = sectionOf(sceneEllipsoid(), sceneProbe(0));
  auto result = snake.initialiseFromSeed(probe.image(sceneProbe(0), 0), truth0.centre + Eigen::Vector2d(0.002, 0.001));
  for (int frame = 0; frame < kFrames; ++frame) {
    if (frame > 0) result = snake.track(probe.image(sceneProbe(frame), frame));
    EXPECT_TRUE(result.tracking()) << "frame " << frame << ": " << result.reason;
    if (!result.tracking()) continue;
    score.add(compare(result.contour.points, sectionOf(sceneEllipsoid(), sceneProbe(frame))));
  }
  score.mean_mm /= std::max(1, score.frames);
  return score;
}

void printRow(const char* method, const char* level, const Score& s) {
  std::printf("| %-14s | %-44s | %6.3f | %6.3f | %6.2f |\n", method, level, s.mean_mm, s.max_mm, s.area_percent);
}

TEST(SegmentationAccuracy, TableOverSpeckleAndContrastLevels) {
  const ImageGeometry g;
  // Bounds sit about 1.5x above the measured figures: a regression shows, speckle noise does not.
  const std::vector<Level> levels = {
      {"B-mode, -10 dB inside", 0.3, std::nullopt, 0.0, 0.25, 0.9, 8.0},
      {"B-mode, -16 dB inside", 0.15, std::nullopt, 0.0, 0.3, 0.8, 9.0},
      {"B-mode, -6 dB inside, frame noise 0.3", 0.5, std::nullopt, 0.3, 0.36, 2.1, 8.0},
      {"B-mode, +6 dB inside (bright object)", 2.0, std::nullopt, 0.0, 0.36, 2.2, 12.0},
      {"B-mode, -10 dB inside, dark rim", 0.3, 0.05, 0.0, 0.2, 1.0, 4.0},
      // A bright rim pulls an edge-based contour onto its inner flank: a known inward bias.
      {"B-mode, -10 dB inside, bright rim (x2)", 0.3, 2.0, 0.0, 0.6, 1.2, 16.0},
  };

  std::printf("\nSegmentation accuracy, %d frames per row, 640x480 at 0.1 mm, ellipsoid 22x14x18 mm\n", kFrames);
  std::printf("| method         | image                                        | mean mm | max mm | area %% |\n");
  std::printf("|----------------|----------------------------------------------|--------|--------|--------|\n");
  for (const auto& level : levels) {
    BModeParameters p;
    p.inside_echogenicity = level.inside_echogenicity;
    p.boundary_echogenicity = level.rim;
    p.frame_noise = level.frame_noise;
    hardware::simulated::BModeImager probe(sceneEllipsoid().field(), g, p);
    const Score s = trackAndScore(probe);
    printRow("polar snake", level.name, s);
    SCOPED_TRACE(level.name);
    EXPECT_EQ(s.frames, kFrames);
    EXPECT_LT(s.mean_mm, level.bound_mean_mm);
    EXPECT_LT(s.max_mm, level.bound_max_mm);
    EXPECT_LT(s.area_percent, level.bound_area_percent);
  }
  hardware::simulated::BinaryImager binary(sceneEllipsoid().field(), g);
  const Score snake_binary = trackAndScore(binary);
  printRow("polar snake", "binary (black on white)", snake_binary);
  EXPECT_LT(snake_binary.mean_mm, 0.05);
  EXPECT_LT(snake_binary.max_mm, 0.3);
  Score contours;
  for (int frame = 0; frame < kFrames; ++frame) {
    const auto sections = segmentBinaryImage(binary.image(sceneProbe(frame), frame), g);
    ASSERT_EQ(sections.size(), 1U);
    contours.add(compare(sections[0].contour.points, sectionOf(sceneEllipsoid(), sceneProbe(frame))));
  }
  contours.mean_mm /= kFrames;
  printRow("binary contour", "binary (black on white)", contours);
  EXPECT_LT(contours.mean_mm, 0.025);
  EXPECT_LT(contours.max_mm, 0.08);
  EXPECT_LT(contours.area_percent, 0.3);
}

}  // namespace
}  // namespace sonoservo::imaging
