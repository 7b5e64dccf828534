// Polar snake: tracking, analytic tangents, loss of track, initialisation errors.
#include <gtest/gtest.h>

#include "snake_scenes.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/polar_snake.hpp"

namespace sonoservo::imaging {
namespace {

using testing::compare;
using testing::sceneEllipsoid;
using testing::sceneProbe;
using testing::sectionOf;

TEST(PolarSnake, TracksAMovingSectionWithAnalyticTangents) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(sceneEllipsoid().field(), g);
  PolarSnake snake(g);
  const auto truth0 = sectionOf(sceneEllipsoid(), sceneProbe(0));
  auto result = snake.initialiseFromSeed(probe.image(sceneProbe(0), 0), truth0.centre + Eigen::Vector2d(0.002, -0.001));
  ASSERT_TRUE(result.tracking());
  EXPECT_EQ(snake.polarity(), ObjectPolarity::Dark);
  for (int frame = 1; frame <= 15; ++frame) {
    result = snake.track(probe.image(sceneProbe(frame), frame));
    ASSERT_TRUE(result.tracking()) << "frame " << frame << ": " << result.reason;
    const auto err = compare(result.contour.points, sectionOf(sceneEllipsoid(), sceneProbe(frame)));
    EXPECT_LT(err.mean, 0.3e-3) << "frame " << frame;
    EXPECT_LT(err.max, 1.0e-3) << "frame " << frame;
  }
  ASSERT_EQ(result.contour.size(), 400U);
  ASSERT_EQ(result.tangents.size(), 400U);
  EXPECT_GT(testing::shoelace(result.contour.points), 0.0);  // counter-clockwise
  // P1 on the +X ray from the centroid (METHOD 9.2).
  EXPECT_NEAR(result.contour.points[0].y(), result.model.centroid().y(), 1e-5);
  EXPECT_GT(result.contour.points[0].x(), result.model.centroid().x());
  for (std::size_t i = 0; i < 400; i += 37) {  // analytic tangent vs central difference of the points
    const Eigen::Vector2d diff =
        (result.contour.points[(i + 1) % 400] - result.contour.points[(i + 399) % 400]).normalized();
    EXPECT_GT(diff.dot(result.tangents[i]), 0.999) << i;
  }
  EXPECT_GT(result.quality, 0.5);
  EXPECT_LE(result.quality, 1.0);
}

TEST(PolarSnake, ReportsLossWhenTheSectionLeavesTheImage) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(sceneEllipsoid().field(), g);
  PolarSnake snake(g);
  auto pose = [](int frame) {  // slide the probe so the object exits through the left edge
    return testing::probeLookingAt(Eigen::Vector3d(0.001 + 1.5e-3 * frame, 0.024, 0.001), 0.024,
                                   Eigen::Vector3d::Zero());
  };
  ASSERT_TRUE(
      snake.initialiseFromSeed(probe.image(pose(0), 0), sectionOf(sceneEllipsoid(), pose(0)).centre).tracking());
  int lost_at = -1;
  for (int frame = 1; frame < 40 && lost_at < 0; ++frame) {
    const auto result = snake.track(probe.image(pose(frame), frame));
    if (!result.tracking()) {
      lost_at = frame;
      EXPECT_TRUE(result.contour.points.empty());
      EXPECT_FALSE(result.reason.empty());
      break;
    }
    // While it claims to track, the contour is right.
    EXPECT_LT(compare(result.contour.points, sectionOf(sceneEllipsoid(), pose(frame))).mean, 0.5e-3) << frame;
  }
  ASSERT_GT(lost_at, 0);
  // Lost only near the left edge (x = -32 mm): the centre about one semi-axis from it.
  const auto truth = sectionOf(sceneEllipsoid(), pose(lost_at));
  EXPECT_LT(truth.centre.x() - truth.semi.maxCoeff(), g.origin.x() + 4e-3);  // search band + window: 3.5 mm
}

TEST(PolarSnake, ReportsLossWhenContrastCollapses) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(sceneEllipsoid().field(), g);
  BModeParameters flat;
  flat.inside_echogenicity = flat.outside_echogenicity;
  flat.boundary_echogenicity.reset();
  hardware::simulated::BModeImager invisible(sceneEllipsoid().field(), g, flat);
  PolarSnake snake(g);
  ASSERT_TRUE(snake.initialiseFromSeed(probe.image(sceneProbe(0), 0), sectionOf(sceneEllipsoid(), sceneProbe(0)).centre)
                  .tracking());
  const auto result = snake.track(invisible.image(sceneProbe(1), 1));
  EXPECT_FALSE(result.tracking());
  EXPECT_NE(result.reason.find("contrast"), std::string::npos) << result.reason;
  // The last good state is kept: the object is found again once visible.
  EXPECT_TRUE(snake.track(probe.image(sceneProbe(2), 2)).tracking());
}

TEST(PolarSnake, StartsFromARoughContour) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(sceneEllipsoid().field(), g);
  const auto truth = sectionOf(sceneEllipsoid(), sceneProbe(0));
  Contour rough;
  for (int i = 0; i < 60; ++i) {  // the true ellipse shrunk by 15 %
    const Eigen::Vector2d p = truth.point(2 * M_PI * i / 60);
    rough.points.push_back(truth.centre + 0.85 * (p - truth.centre));
  }
  PolarSnake snake(g);
  const auto result = snake.initialiseFromContour(probe.image(sceneProbe(0), 0), rough);
  ASSERT_TRUE(result.tracking());
  EXPECT_LT(compare(result.contour.points, truth).mean, 0.3e-3);
}

TEST(PolarSnake, SegmentsBinaryImagesToo) {
  const ImageGeometry g;
  hardware::simulated::BinaryImager probe(sceneEllipsoid().field(), g);
  PolarSnake snake(g);
  const auto truth = sectionOf(sceneEllipsoid(), sceneProbe(0));
  const auto result = snake.initialiseFromSeed(probe.image(sceneProbe(0), 0), truth.centre);
  ASSERT_TRUE(result.tracking());
  const auto err = compare(result.contour.points, truth);
  EXPECT_LT(err.mean, 0.1e-3);
  EXPECT_LT(std::abs(err.area_error), 0.02);
}

TEST(PolarSnake, BadInputGivesClearErrors) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(sceneEllipsoid().field(), g);
  const cv::Mat image = probe.image(sceneProbe(0), 0);
  PolarSnake snake(g);
  EXPECT_THROW(snake.track(image), std::logic_error);
  EXPECT_THROW(snake.initialiseFromSeed(image, Eigen::Vector2d(0.05, 0.02)), SegmentationError);  // outside the image
  try {  // in the image but in the background, far from the object
    snake.initialiseFromSeed(image, Eigen::Vector2d(-0.028, 0.004));
    ADD_FAILURE() << "a seed outside the object was accepted";
  } catch (const SegmentationError& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(snake.initialiseFromSeed(cv::Mat(), Eigen::Vector2d(0, 0.02)), InvalidImage);
  EXPECT_THROW(snake.initialiseFromSeed(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0)), Eigen::Vector2d(0, 0.02)),
               InvalidImage);
  EXPECT_THROW(snake.initialiseFromSeed(cv::Mat(100, 100, CV_8UC1, cv::Scalar::all(0)), Eigen::Vector2d(0, 0.02)),
               InvalidImage);
  EXPECT_THROW(snake.initialiseFromSeed(image, Eigen::Vector2d(std::nan(""), 0.02)), SegmentationError);
  EXPECT_THROW(snake.initialiseFromContour(image, Contour{}), InvalidContour);
  ASSERT_TRUE(snake.initialiseFromSeed(image, sectionOf(sceneEllipsoid(), sceneProbe(0)).centre).tracking());
  EXPECT_THROW(snake.track(cv::Mat(480, 641, CV_8UC1, cv::Scalar::all(0))), InvalidImage);
  PolarSnakeOptions bad;
  bad.rays = 3;
  EXPECT_THROW(PolarSnake(g, bad), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::imaging
