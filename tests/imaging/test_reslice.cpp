// Reslicing against analytic truth: a linear intensity field is reproduced exactly by trilinear
// interpolation, and a sphere's label volume gives the analytic circular section.
#include <gtest/gtest.h>

#include "ellipsoid_truth.hpp"
#include "sonoservo/hardware/simulated/volume_imager.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/image_plane.hpp"
#include "sonoservo/imaging/reslice.hpp"
#include "sonoservo/imaging/volume_generators.hpp"

namespace sonoservo::imaging {
namespace {

ImageGeometry smallGeometry() {
  ImageGeometry g;
  g.width_px = 160;
  g.height_px = 120;
  g.spacing_x = g.spacing_y = 2e-4;
  g.origin = Eigen::Vector2d(-0.016, 0.0);
  return g;
}

double linearField(const Eigen::Vector3d& p) { return 10.0 + 1000.0 * p.x() - 2000.0 * p.y() + 500.0 * p.z(); }

TEST(Reslice, ReproducesALinearFieldAtAnObliquePose) {
  Vector6d volume_pose;
  volume_pose << -0.03, -0.01, -0.03, 0.1, 0.2, -0.3;
  Volume volume(Eigen::Vector3i(120, 110, 100), Eigen::Vector3d(5e-4, 6e-4, 7e-4), Pose::fromVector(volume_pose));
  volume.storedType = VoxelType::Float32;
  for (int k = 0; k < 100; ++k)
    for (int j = 0; j < 110; ++j)
      for (int i = 0; i < 120; ++i)
        volume.at(i, j, k) = static_cast<float>(linearField(volume.voxelToWorld({double(i), double(j), double(k)})));
  const ImageGeometry g = smallGeometry();
  const Pose probe =
      testing::probeLookingAt(Eigen::Vector3d(0.005, 0.02, 0.01), 0.012, Eigen::Vector3d(0.3, -0.2, 0.4));
  const cv::Mat image = resliceVolume(volume, probe, g, -1.0F);
  const ImagePlane plane(probe, g);
  int inside = 0;
  for (int r = 0; r < g.height_px; r += 7)
    for (int c = 0; c < g.width_px; c += 5) {
      const Eigen::Vector3d world =
          probe.transform(Eigen::Vector3d(g.pixelToProbe(c, r).x(), g.pixelToProbe(c, r).y(), 0.0));
      ASSERT_TRUE(world.isApprox(plane.pixel(c, r), 1e-12));
      const Eigen::Vector3d idx = volume.worldToVoxel(world);
      const bool in = (idx.array() >= 0.0).all() && (idx.array() <= (volume.size().cast<double>().array() - 1.0)).all();
      if (!in) {
        EXPECT_EQ(image.at<float>(r, c), -1.0F);
        continue;
      }
      ++inside;
      EXPECT_NEAR(image.at<float>(r, c), linearField(world), 1e-3) << "pixel " << c << "," << r;
    }
  EXPECT_GT(inside, 200);
}

TEST(Reslice, LabelVolumeOfASphereGivesTheAnalyticCircle) {
  const double radius = 0.008;
  const Eigen::Vector3d centre(0.001, 0.02, -0.002);
  const testing::Ellipsoid sphere{Eigen::Vector3d::Constant(radius), Pose{Eigen::Matrix3d::Identity(), centre}};
  VolumeBox box;
  box.min_corner = Eigen::Vector3d(-0.012, 0.008, -0.014);
  box.max_corner = Eigen::Vector3d(0.014, 0.032, 0.01);
  box.spacing = 2e-4;
  auto labels = std::make_shared<Volume>(makeLabelVolume(*sphere.field(), box));
  hardware::simulated::VolumeImagerOptions options;
  options.rendering = hardware::simulated::VolumeRendering::LabelsBinary;
  ImageGeometry g = smallGeometry();
  g.spacing_x = g.spacing_y = 1e-4;
  g.width_px = 320;
  g.height_px = 240;
  hardware::simulated::VolumeImager probe(labels, g, options);
  for (double offset : {0.0, 0.003, 0.006}) {  // planes at several distances from the centre
    const Pose pose = testing::probeLookingAt(centre + Eigen::Vector3d(0, 0, offset), 0.012, Eigen::Vector3d::Zero());
    const auto sections = segmentBinaryImage(probe.image(pose, 0), g);
    ASSERT_EQ(sections.size(), 1U);
    const auto truth = testing::sectionOf(sphere, pose);
    const auto err = testing::compare(sections[0].contour.points, truth);
    // Voxel-centre labels put the surface within half a voxel (0.1 mm) of the truth.
    EXPECT_LT(err.mean, 0.6 * box.spacing) << "offset " << offset;
    EXPECT_LT(err.max, 1.5 * box.spacing) << "offset " << offset;
  }
}

TEST(Reslice, RejectsBadInput) {
  const ImageGeometry g = smallGeometry();
  EXPECT_THROW(resliceVolume(Volume(), Pose::identity(), g), std::invalid_argument);
  Volume v(Eigen::Vector3i(2, 2, 2), Eigen::Vector3d::Constant(1e-3));
  Pose nan_pose;
  nan_pose.translation.x() = std::nan("");
  EXPECT_THROW(resliceVolume(v, nan_pose, g), std::invalid_argument);
  ImageGeometry bad = g;
  bad.width_px = 0;
  EXPECT_THROW(resliceVolume(v, Pose::identity(), bad), std::invalid_argument);
  EXPECT_THROW(hardware::simulated::VolumeImager(nullptr, g), std::invalid_argument);
  hardware::simulated::VolumeImagerOptions window;
  window.window_high = window.window_low;
  EXPECT_THROW(hardware::simulated::VolumeImager(std::make_shared<Volume>(v), g, window), std::invalid_argument);
}

TEST(Reslice, IntensityWindowMapsToGreyLevels) {
  auto v = std::make_shared<Volume>(Eigen::Vector3i(4, 4, 4), Eigen::Vector3d::Constant(0.02),
                                    Pose{Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.04, -0.01, -0.03)}, 150.0F);
  hardware::simulated::VolumeImagerOptions options;
  options.window_low = 100.0F;
  options.window_high = 200.0F;
  hardware::simulated::VolumeImager probe(v, smallGeometry(), options);
  const cv::Mat image = probe.image(Pose::identity(), 0);
  EXPECT_EQ(image.type(), CV_8UC1);
  EXPECT_NEAR(image.at<unsigned char>(60, 80), 127.5, 0.6);  // (150 - 100) / 100 * 255
}

}  // namespace
}  // namespace sonoservo::imaging
