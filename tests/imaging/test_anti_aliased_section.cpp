// Binary images with an edge ramp (anti_aliased_section.hpp): the sub-pixel segmentation must
// recover the analytic ellipse section far better than from hard one-pixel edges, and the
// recovered section must move continuously with the probe (no pixel steps).
#include <gtest/gtest.h>

#include "ellipsoid_truth.hpp"
#include "sonoservo/imaging/polar_resampling.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/imaging/anti_aliased_section.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"

namespace sonoservo::imaging {
namespace {

using testing::Ellipsoid;

const Ellipsoid kAntiAliasedEgg{
    Eigen::Vector3d(0.012, 0.007, 0.009),
    Pose::fromVector(Vector6d((Vector6d() << 0.002, 0.024, 0.0, 0.2, -0.3, 0.5).finished()))};

hardware::simulated::BinaryImager probeWithEdges(double edge_px) {
  hardware::simulated::BinaryImagerOptions options;
  options.edge_px = edge_px;
  return hardware::simulated::BinaryImager(kAntiAliasedEgg.field(), ImageGeometry{}, options);
}

testing::ContourError segmentationError(hardware::simulated::BinaryImager& probe, const Pose& pose) {
  const auto sections = segmentBinaryImage(probe.image(pose, 0), probe.geometry());
  if (sections.size() != 1) ADD_FAILURE() << sections.size() << " sections";
  return sections.empty() ? testing::ContourError{1.0, 1.0, 1.0}
                          : testing::compare(sections[0].contour.points, testing::sectionOf(kAntiAliasedEgg, pose));
}

TEST(AntiAliasedSection, SubPixelSegmentationRecoversTheAnalyticSection) {
  auto hard = probeWithEdges(0.0), ramped = probeWithEdges(3.0);
  const double pixel = ImageGeometry{}.spacing_x;
  for (const Eigen::Vector3d& tilt :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(-0.4, 0.3, 0.6)}) {
    SCOPED_TRACE(tilt.transpose());
    const Pose pose = testing::probeLookingAt(Eigen::Vector3d(0.002, 0.024, 0.002), 0.024, tilt);
    const auto from_hard = segmentationError(hard, pose), from_ramp = segmentationError(ramped, pose);
    EXPECT_LT(from_ramp.max, 0.03 * pixel);
    EXPECT_LT(from_ramp.mean, 0.01 * pixel);
    EXPECT_LT(std::abs(from_ramp.area_error), 1e-4);
    EXPECT_GT(from_hard.max, 5 * from_ramp.max);  // what the ramp is for
  }
}

TEST(AntiAliasedSection, TheCentroidMovesSmoothlyWithTheProbe) {
  // Slide the probe by 1/20 pixel steps: from hard edges the centroid sticks and jumps; from the
  // ramp it follows the analytic section's centroid.
  auto ramped = probeWithEdges(3.0);
  const double pixel = ImageGeometry{}.spacing_x;
  double worst = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const Pose pose = testing::probeLookingAt(Eigen::Vector3d(0.002 + k * pixel / 20, 0.024, 0.002), 0.024,
                                              Eigen::Vector3d(0.1, -0.1, 0.2));
    const auto sections = segmentBinaryImage(ramped.image(pose, 0), ramped.geometry());
    ASSERT_EQ(sections.size(), 1U);
    const Eigen::Vector2d measured = polygonCentroid(sections[0].contour.points);
    worst = std::max(worst, (measured - testing::sectionOf(kAntiAliasedEgg, pose).centre).norm());
  }
  EXPECT_LT(worst, 0.005 * pixel);
}

TEST(AntiAliasedSection, LevelsFollowTheDistanceToTheBoundary) {
  const ImageGeometry g;
  const Pose pose = testing::probeLookingAt(Eigen::Vector3d(0.002, 0.024, 0.0), 0.024, Eigen::Vector3d::Zero());
  const cv::Mat image = antiAliasedSection(*kAntiAliasedEgg.field(), pose, g, {3.0, {}});
  // Pixels deep inside / far outside stay saturated; intermediate levels only on a thin band.
  const auto truth = testing::sectionOf(kAntiAliasedEgg, pose);
  const cv::Point centre(static_cast<int>((truth.centre.x() - g.origin.x()) / g.spacing_x),
                         static_cast<int>((truth.centre.y() - g.origin.y()) / g.spacing_y));
  EXPECT_EQ(image.at<unsigned char>(centre), 255);
  EXPECT_EQ(image.at<unsigned char>(0, 0), 0);
  cv::Mat partial = (image > 0) & (image < 255);
  const double perimeter_px = 2 * M_PI * std::sqrt((truth.semi.squaredNorm()) / 2) / g.spacing_x;
  EXPECT_GT(cv::countNonZero(partial), 2.0 * perimeter_px);  // ~3 pixels across the edge
  EXPECT_LT(cv::countNonZero(partial), 4.0 * perimeter_px);
}

TEST(AntiAliasedSection, BadOptionsAreRejected) {
  const ImageGeometry g;
  EXPECT_THROW(antiAliasedSection(*kAntiAliasedEgg.field(), Pose::identity(), g, {0.0, {}}), std::invalid_argument);
  EXPECT_THROW(antiAliasedSection(*kAntiAliasedEgg.field(), Pose::identity(), g, {std::nan(""), {}}),
               std::invalid_argument);
  hardware::simulated::BinaryImagerOptions options;
  options.edge_px = -1.0;
  EXPECT_THROW(hardware::simulated::BinaryImager(kAntiAliasedEgg.field(), g, options), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::imaging
