// The pipeline's segmentation keeps each section's identity from image to image: two discs whose
// areas swap order keep their ids (ordering by area would swap the stacked features, METHOD 10.3);
// the seed point names id 0 on the first image; a new section takes the lowest free id.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sonoservo/pipeline/image_segmenter.hpp"

namespace sonoservo::pipeline {
namespace {

struct Disc {
  Eigen::Vector2d centre;  ///< probe frame, m
  double radius;           ///< m
};

ImageGeometry geometry() {
  ImageGeometry g;
  g.width_px = 320;
  g.height_px = 240;
  g.spacing_x = g.spacing_y = 1e-4;
  g.origin = {-0.016, 0.0};
  return g;
}

// Black discs on white (the binary imager's convention).
cv::Mat image(const std::vector<Disc>& discs) {
  const ImageGeometry g = geometry();
  cv::Mat m(g.height_px, g.width_px, CV_8UC1, cv::Scalar(255));
  for (const Disc& d : discs) {
    const Eigen::Vector2d px = g.probeToPixel(d.centre);
    cv::circle(m, cv::Point(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y()))),
               static_cast<int>(std::lround(d.radius / g.spacing_x)), cv::Scalar(0), cv::FILLED, cv::LINE_AA);
  }
  return m;
}

SegmenterSettings binary(int sections, std::optional<Eigen::Vector2d> seed = std::nullopt) {
  SegmenterSettings s;
  s.method = config::Segmentation::Threshold;
  s.sections = sections;
  s.binary.resample_points = 120;
  s.seed_point = seed;
  return s;
}

Eigen::Vector2d centroid(const Contour& c) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : c.points) sum += p;
  return sum / static_cast<double>(c.points.size());
}

// The id whose contour's centroid is within 0.5 mm of `centre` (-1: none).
int idAt(const std::vector<SegmentedContour>& found, const Eigen::Vector2d& centre) {
  for (const auto& s : found)
    if ((centroid(s.contour) - centre).norm() < 0.5e-3) return static_cast<int>(s.id);
  return -1;
}

TEST(ImageSegmenter, SectionsKeepTheirIdsWhenTheirAreasSwapOrder) {
  ImageSegmenter segmenter(geometry(), binary(2), nullptr);
  const Eigen::Vector2d a(-0.006, 0.012), b(0.006, 0.012);
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;  // A shrinks from 4 to 2 mm while B grows from 2 to 4 mm, both drift
    const Eigen::Vector2d drift(0.0, 0.002 * t);
    const auto found = segmenter.segment(image({{a + drift, 0.004 - 0.002 * t}, {b + drift, 0.002 + 0.002 * t}}));
    ASSERT_EQ(found.size(), 2u) << "image " << k << ": " << segmenter.lastProblem();
    EXPECT_EQ(found[0].id, 0u);
    EXPECT_EQ(found[1].id, 1u);
    EXPECT_EQ(idAt(found, a + drift), 0) << "image " << k << ": the first (then larger) disc changed id";
    EXPECT_EQ(idAt(found, b + drift), 1) << "image " << k;
  }
}

TEST(ImageSegmenter, TheSeedPointNamesSectionZeroOnTheFirstImage) {
  const Eigen::Vector2d big(-0.006, 0.012), small(0.006, 0.012);
  const std::vector<Disc> discs{{big, 0.004}, {small, 0.002}};
  ImageSegmenter by_area(geometry(), binary(2), nullptr);
  EXPECT_EQ(idAt(by_area.segment(image(discs)), big), 0);
  ImageSegmenter seeded(geometry(), binary(2, small), nullptr);
  const auto found = seeded.segment(image(discs));
  EXPECT_TRUE(seeded.seedFound());
  EXPECT_EQ(idAt(found, small), 0);
  EXPECT_EQ(idAt(found, big), 1);
  ImageSegmenter missed(geometry(), binary(2, Eigen::Vector2d(0.0, 0.020)), nullptr);
  EXPECT_EQ(missed.segment(image(discs)).size(), 2u);
  EXPECT_FALSE(missed.seedFound());
}

TEST(ImageSegmenter, ANewSectionTakesTheLowestFreeIdAndOnlyIdsBelowSectionsAreDelivered) {
  const Eigen::Vector2d a(-0.008, 0.012), b(0.0, 0.012), c(0.008, 0.012);
  ImageSegmenter segmenter(geometry(), binary(2), nullptr);
  auto found = segmenter.segment(image({{a, 0.003}, {b, 0.0025}, {c, 0.002}}));  // ids by area: a 0, b 1, c 2
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(idAt(found, a), 0);
  EXPECT_EQ(idAt(found, b), 1);
  found = segmenter.segment(image({{b, 0.0025}, {c, 0.002}}));  // a leaves: b and c keep 1 and 2
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(idAt(found, b), 1);
  const Eigen::Vector2d d(0.0, 0.006);
  found = segmenter.segment(image({{b, 0.0025}, {c, 0.002}, {d, 0.0015}}));  // d is new: the free id 0
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(idAt(found, d), 0);
  EXPECT_EQ(idAt(found, b), 1);
}

TEST(ImageSegmenter, AnImageWithoutSectionsKeepsTheIds) {
  const Eigen::Vector2d a(-0.006, 0.012), b(0.006, 0.012);
  ImageSegmenter segmenter(geometry(), binary(2), nullptr);
  (void)segmenter.segment(image({{a, 0.004}, {b, 0.002}}));
  EXPECT_TRUE(segmenter.segment(image({})).empty());
  EXPECT_FALSE(segmenter.lastProblem().empty());
  const auto found = segmenter.segment(image({{a, 0.002}, {b, 0.004}}));
  EXPECT_EQ(idAt(found, a), 0);
  EXPECT_EQ(idAt(found, b), 1);
}

}  // namespace
}  // namespace sonoservo::pipeline
