// Contour pictures: current contour in green, desired in red, at the right pixels.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "sonoservo/imaging/contour_overlay.hpp"
#include "sonoservo/imaging/errors.hpp"

namespace sonoservo::imaging {
namespace {

Contour circle(const Eigen::Vector2d& centre, double radius) {
  Contour c;
  for (int i = 0; i < 200; ++i)
    c.points.push_back(centre + radius * Eigen::Vector2d(std::cos(2 * M_PI * i / 200), std::sin(2 * M_PI * i / 200)));
  return c;
}

TEST(ContourOverlay, WritesAPngWithGreenCurrentAndRedDesired) {
  const ImageGeometry g;
  const cv::Mat image(g.height_px, g.width_px, CV_8UC1, cv::Scalar::all(128));
  const auto path =
      (std::filesystem::temp_directory_path() / ("overlay_" + std::to_string(::getpid()) + ".png")).string();
  const Contour current = circle(Eigen::Vector2d(-0.01, 0.02), 0.005),
                desired = circle(Eigen::Vector2d(0.01, 0.025), 0.006);
  writeContourOverlayPng(path, image, g, {current}, {desired});
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), image.size());
  auto pixel = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d px = g.probeToPixel(p);
    return back.at<cv::Vec3b>(static_cast<int>(std::lround(px.y())), static_cast<int>(std::lround(px.x())));
  };
  const cv::Vec3b on_current = pixel(current.points[50]), on_desired = pixel(desired.points[50]);
  EXPECT_GT(on_current[1], on_current[2] + 40);  // green dominates
  EXPECT_GT(on_desired[2], on_desired[1] + 40);  // red dominates
  const cv::Vec3b away = pixel(Eigen::Vector2d(0.0, 0.045));
  EXPECT_EQ(away, cv::Vec3b(128, 128, 128));
}

TEST(ContourOverlay, BadInputGivesClearErrors) {
  const ImageGeometry g;
  const cv::Mat image(g.height_px, g.width_px, CV_8UC1, cv::Scalar::all(0));
  EXPECT_THROW(drawContourOverlay(cv::Mat(), g, {}, {}), InvalidImage);
  Contour bad;
  bad.points = {Eigen::Vector2d(0, 0.01), Eigen::Vector2d(std::nan(""), 0.01), Eigen::Vector2d(0.01, 0.02)};
  EXPECT_THROW(drawContourOverlay(image, g, {bad}, {}), std::invalid_argument);
  EXPECT_THROW(writeContourOverlayPng("/nonexistent-dir/x.png", image, g, {}, {}), std::runtime_error);
}

}  // namespace
}  // namespace sonoservo::imaging
