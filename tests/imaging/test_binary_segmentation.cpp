// Binary segmentation against the exact ellipse sections of ellipsoids rendered by BinaryImager.
#include <gtest/gtest.h>

#include "ellipsoid_truth.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/section_mask.hpp"

namespace sonoservo::imaging {
namespace {

using testing::Ellipsoid;

const Ellipsoid kEgg{Eigen::Vector3d(0.012, 0.007, 0.009),
                     Pose::fromVector(Vector6d((Vector6d() << 0.002, 0.024, 0.0, 0.2, -0.3, 0.5).finished()))};

TEST(SectionMask, CoarseToFineMatchesPerPixelEvaluation) {
  const ImageGeometry g;
  const auto field = kEgg.field();
  const Pose pose = testing::probeLookingAt(Eigen::Vector3d(0.002, 0.024, 0.003), 0.024, Eigen::Vector3d(0.1, 0.2, 0));
  SectionMaskOptions exact, coarse;
  exact.block_px = 1;
  coarse.block_px = 8;
  const cv::Mat a = sectionMask(*field, pose, g, exact), b = sectionMask(*field, pose, g, coarse);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_GT(cv::countNonZero(a), 10000);
}

TEST(BinarySegmentation, SubPixelContourMatchesTheAnalyticSection) {
  const ImageGeometry g;  // 640 x 480 at 0.1 mm
  hardware::simulated::BinaryImager probe(kEgg.field(), g);
  for (const Eigen::Vector3d& tilt :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(-0.4, 0.3, 0.6)}) {
    const Pose pose = testing::probeLookingAt(Eigen::Vector3d(0.002, 0.024, 0.002), 0.024, tilt);
    const auto sections = segmentBinaryImage(probe.image(pose, 0), g);
    ASSERT_EQ(sections.size(), 1U);
    const auto& s = sections[0];
    const auto truth = testing::sectionOf(kEgg, pose);
    const auto err = testing::compare(s.contour.points, truth);
    SCOPED_TRACE(tilt.transpose());
    EXPECT_LT(err.mean, 0.25 * g.spacing_x);  // sub-pixel: well under the pixel size
    EXPECT_LT(err.max, 0.8 * g.spacing_x);
    EXPECT_LT(std::abs(err.area_error), 0.003);
    EXPECT_GT(testing::shoelace(s.contour.points), 0.0);  // counter-clockwise in probe (x, y)
    EXPECT_NEAR(s.area, truth.area(), 0.003 * truth.area());
    EXPECT_GT(s.quality, 0.95);
  }
}

TEST(BinarySegmentation, BothPolaritiesAndSeveralSections) {
  const ImageGeometry g;
  const Ellipsoid small{Eigen::Vector3d(0.004, 0.004, 0.004),
                        Pose{Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.015, 0.03, 0)}};
  const Ellipsoid big{Eigen::Vector3d(0.008, 0.006, 0.006),
                      Pose{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.01, 0.02, 0)}};
  auto both = std::make_shared<FunctionField>([&](const Eigen::Vector3d& p) {
    return std::min(ellipsoidField(p, small.semi_axes, small.world_T_object),
                    ellipsoidField(p, big.semi_axes, big.world_T_object));
  });
  for (bool dark : {true, false}) {
    hardware::simulated::BinaryImagerOptions options;
    options.object_level = dark ? 0 : 255;
    options.background_level = dark ? 255 : 0;
    hardware::simulated::BinaryImager probe(both, g, options);
    const auto sections = segmentBinaryImage(probe.image(Pose::identity(), 0), g);
    ASSERT_EQ(sections.size(), 2U) << "dark " << dark;
    EXPECT_LT(testing::compare(sections[0].contour.points, testing::sectionOf(big, Pose::identity())).max, 1e-4);
    EXPECT_LT(testing::compare(sections[1].contour.points, testing::sectionOf(small, Pose::identity())).max, 1e-4);
  }
}

TEST(BinarySegmentation, PolarResamplingGivesTheRequestedPoints) {
  const ImageGeometry g;
  hardware::simulated::BinaryImager probe(kEgg.field(), g);
  BinarySegmentationOptions options;
  options.resample_points = 400;
  const Pose pose = testing::probeLookingAt(Eigen::Vector3d(0.002, 0.024, 0.0), 0.024, Eigen::Vector3d::Zero());
  const auto sections = segmentBinaryImage(probe.image(pose, 0), g, options);
  ASSERT_EQ(sections.size(), 1U);
  EXPECT_EQ(sections[0].contour.size(), 400U);
  EXPECT_LT(testing::compare(sections[0].contour.points, testing::sectionOf(kEgg, pose)).max, 1e-4);
}

TEST(BinarySegmentation, BadImagesGiveClearErrors) {
  const ImageGeometry g;
  EXPECT_THROW(segmentBinaryImage(cv::Mat(), g), InvalidImage);
  EXPECT_THROW(segmentBinaryImage(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0)), g), InvalidImage);
  EXPECT_THROW(segmentBinaryImage(cv::Mat(480, 640, CV_16UC1, cv::Scalar::all(0)), g), InvalidImage);
  EXPECT_THROW(segmentBinaryImage(cv::Mat(240, 320, CV_8UC1, cv::Scalar::all(0)), g), InvalidImage);
  try {
    segmentBinaryImage(cv::Mat(240, 320, CV_8UC1, cv::Scalar::all(0)), g);
  } catch (const InvalidImage& e) {
    EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(segmentBinaryImage(cv::Mat(480, 640, CV_8UC1, cv::Scalar::all(255)), g).empty());  // no object
  BinarySegmentationOptions bad;
  bad.threshold = 0;
  EXPECT_THROW(segmentBinaryImage(cv::Mat(480, 640, CV_8UC1, cv::Scalar::all(255)), g, bad), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::imaging
