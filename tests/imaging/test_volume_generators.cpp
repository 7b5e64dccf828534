// The synthetic phantom volumes: the egg volume shows a darker egg section where the analytic egg
// is; the asymmetric label volume matches its field and has no mirror symmetry.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sonoservo/hardware/simulated/volume_imager.hpp"
#include "sonoservo/imaging/section_mask.hpp"
#include "sonoservo/imaging/volume_generators.hpp"

namespace sonoservo::imaging {
namespace {

VolumeBox coarseBox() {
  VolumeBox box;
  box.spacing = 0.5e-3;  // coarse: keeps the test fast
  return box;
}

TEST(VolumeGenerators, EggVolumeIsDarkerInsideTheEgg) {
  const EggShape egg;
  auto volume = std::make_shared<Volume>(makeEggVolume(egg, coarseBox()));
  EXPECT_EQ(volume->storedType, VoxelType::UInt8);
  ImageGeometry g;
  g.width_px = 200;
  g.height_px = 160;
  g.spacing_x = g.spacing_y = 2.5e-4;
  g.origin = Eigen::Vector2d(-0.025, 0.005);
  hardware::simulated::VolumeImager probe(volume, g);
  const cv::Mat image = probe.image(Pose::identity(), 0);  // the plane z = 0 through the egg's centre
  SectionMaskOptions exact;
  exact.block_px = 1;
  const cv::Mat inside = sectionMask(*makeEggField(egg), Pose::identity(), g, exact);
  cv::Mat core, outside;
  cv::erode(inside, core, cv::Mat(), cv::Point(-1, -1), 6);
  cv::dilate(inside, outside, cv::Mat(), cv::Point(-1, -1), 6);
  outside = (outside == 0) & (image > 0);  // inside the volume but off the egg
  ASSERT_GT(cv::countNonZero(core), 1000);
  const double grey_per_db = 255.0 / BModeParameters{}.dynamic_range_db;
  const double contrast_db = (cv::mean(image, outside)[0] - cv::mean(image, core)[0]) / grey_per_db;
  EXPECT_NEAR(contrast_db, -20.0 * std::log10(BModeParameters{}.inside_echogenicity), 3.0);
}

TEST(VolumeGenerators, AsymmetricLabelsMatchTheirFieldAndAreNotMirrorSymmetric) {
  const auto field = makeAsymmetricField();
  const Volume labels = makeLabelVolume(*field, coarseBox());
  EXPECT_EQ(labels.content, VolumeContent::Labels);
  int agree = 0, total = 0, inside = 0, mirrored_x = 0, mirrored_y = 0;
  const Eigen::Vector3d centre(0, 0.025, 0);
  for (int k = 0; k < labels.size().z(); k += 3)
    for (int j = 0; j < labels.size().y(); j += 3)
      for (int i = 0; i < labels.size().x(); i += 3) {
        const Eigen::Vector3d p = labels.voxelToWorld(Eigen::Vector3d(i, j, k));
        const bool in = labels.at(i, j, k) > 0.5F;
        agree += in == field->contains(p) ? 1 : 0;
        ++total;
        if (!in) continue;
        ++inside;
        mirrored_x += field->contains(Eigen::Vector3d(2 * centre.x() - p.x(), p.y(), p.z())) ? 1 : 0;
        mirrored_y += field->contains(Eigen::Vector3d(p.x(), 2 * centre.y() - p.y(), p.z())) ? 1 : 0;
      }
  EXPECT_EQ(agree, total);
  ASSERT_GT(inside, 100);
  EXPECT_LT(mirrored_x, 0.9 * inside);
  EXPECT_LT(mirrored_y, 0.9 * inside);
}

}  // namespace
}  // namespace sonoservo::imaging
