// The B-mode simulator: deterministic, speckle fixed in the tissue (probe motion shifts it
// consistently), echogenicity contrast and attenuation as configured.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "ellipsoid_truth.hpp"
#include "sonoservo/hardware/simulated/bmode_imager.hpp"
#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/scatterer_field.hpp"
#include "sonoservo/imaging/section_mask.hpp"

namespace sonoservo::imaging {
namespace {

const testing::Ellipsoid kBlob{Eigen::Vector3d(0.01, 0.007, 0.008),
                               Pose{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0.024, 0)}};

double correlation(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat fa, fb;
  a.convertTo(fa, CV_64F);
  b.convertTo(fb, CV_64F);
  fa -= cv::mean(fa)[0];
  fb -= cv::mean(fb)[0];
  return fa.dot(fb) / std::sqrt(fa.dot(fa) * fb.dot(fb));
}

/// Background-only field so that correlations measure speckle, not the object.
std::shared_ptr<ObjectField> nothing() {
  return std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return 1.0; });
}

BModeParameters noRim() {
  BModeParameters p;
  p.boundary_echogenicity.reset();
  return p;
}

TEST(BModeImager, IsDeterministicForASeed) {
  const ImageGeometry g;
  hardware::simulated::BModeImager a(kBlob.field(), g), b(kBlob.field(), g);
  BModeParameters other;
  other.seed = 2;
  hardware::simulated::BModeImager c(kBlob.field(), g, other);
  const Pose pose = Pose::identity();
  const cv::Mat ia = a.image(pose, 0);
  EXPECT_EQ(ia.type(), CV_8UC1);
  EXPECT_EQ(ia.cols, 640);
  EXPECT_EQ(ia.rows, 480);
  EXPECT_EQ(cv::countNonZero(ia != b.image(pose, 5)), 0);  // no frame noise: frame index is irrelevant
  EXPECT_LT(correlation(ia, c.image(pose, 0)), 0.5);       // another seed, other speckle
}

TEST(BModeImager, FrameNoiseChangesFramesButNotTheSpeckle) {
  const ImageGeometry g;
  BModeParameters p = noRim();
  p.frame_noise = 0.3;
  hardware::simulated::BModeImager probe(nothing(), g, p);
  const cv::Mat f0 = probe.image(Pose::identity(), 0), f0_again = probe.image(Pose::identity(), 0);
  const cv::Mat f1 = probe.image(Pose::identity(), 1);
  EXPECT_EQ(cv::countNonZero(f0 != f0_again), 0);
  EXPECT_GT(cv::countNonZero(f0 != f1), 1000);
  EXPECT_GT(correlation(f0, f1), 0.6);  // same tissue, different electronic noise
}

TEST(BModeImager, InPlaneTranslationShiftsTheSpeckle) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(nothing(), g, noRim());
  const int shift_cols = 13, shift_rows = 7;
  Pose moved;
  moved.translation = Eigen::Vector3d(shift_cols * g.spacing_x, shift_rows * g.spacing_y, 0.0);
  const cv::Mat a = probe.image(Pose::identity(), 0), b = probe.image(moved, 0);
  // Pixel (c, r) of the moved probe sees the tissue at pixel (c + 13, r + 7) of the first image.
  const cv::Rect in_a(shift_cols + 20, shift_rows + 20, 500, 400), in_b(20, 20, 500, 400);
  // Same scatterers; what is lost comes from the lateral interpolation of decimated columns.
  EXPECT_GT(correlation(a(in_a), b(in_b)), 0.93);
  EXPECT_LT(correlation(a(in_b), b(in_b)), 0.3);  // unshifted comparison: uncorrelated
}

TEST(BModeImager, RotationAboutTheImageNormalRotatesTheSpeckle) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(nothing(), g, noRim());
  const double angle = 0.05;
  Pose rotated;
  rotated.rotation = rotationFromVector(Eigen::Vector3d(0, 0, angle));
  const cv::Mat a = probe.image(Pose::identity(), 0), b = probe.image(rotated, 0);
  // Resample the first image where each pixel of the rotated probe looks, then correlate.
  cv::Mat map_x(g.height_px, g.width_px, CV_32F), map_y(g.height_px, g.width_px, CV_32F);
  for (int r = 0; r < g.height_px; ++r)
    for (int c = 0; c < g.width_px; ++c) {
      const Eigen::Vector2d p = g.pixelToProbe(c, r);
      const Eigen::Vector3d w = rotated.transform(Eigen::Vector3d(p.x(), p.y(), 0));
      const Eigen::Vector2d px = g.probeToPixel(w.head<2>());
      map_x.at<float>(r, c) = static_cast<float>(px.x());
      map_y.at<float>(r, c) = static_cast<float>(px.y());
    }
  cv::Mat warped;
  cv::remap(a, warped, map_x, map_y, cv::INTER_LINEAR);
  const cv::Rect centre(160, 120, 320, 240);
  EXPECT_GT(correlation(warped(centre), b(centre)), 0.7);  // bilinear resampling of speckle costs some
  EXPECT_LT(correlation(a(centre), b(centre)), 0.5);
}

TEST(BModeImager, OutOfPlaneMotionDecorrelatesGradually) {
  const ImageGeometry g;
  hardware::simulated::BModeImager probe(nothing(), g, noRim());
  const cv::Mat a = probe.image(Pose::identity(), 0);
  auto correlationAt = [&](double dz) {
    Pose moved;
    moved.translation.z() = dz;
    return correlation(a, probe.image(moved, 0));
  };
  const double near = correlationAt(0.02e-3), mid = correlationAt(0.06e-3), far = correlationAt(1.0e-3);
  EXPECT_GT(near, 0.9);  // 0.02 mm: the same scatterers
  EXPECT_GT(near, mid);
  EXPECT_GT(mid, far);
  EXPECT_LT(far, 0.15);  // 1 mm: new scatterers
}

TEST(BModeImager, ObjectIsDarkerByItsEchogenicityAndDepthAttenuates) {
  const ImageGeometry g;
  BModeParameters p = noRim();
  p.inside_echogenicity = 0.1;  // -20 dB
  p.attenuation_db_per_m = 0.0;
  hardware::simulated::BModeImager probe(kBlob.field(), g, p);
  const cv::Mat image = probe.image(Pose::identity(), 0);
  SectionMaskOptions exact;
  exact.block_px = 1;
  cv::Mat inside = sectionMask(*kBlob.field(), Pose::identity(), g, exact), core, outside;
  cv::erode(inside, core, cv::Mat(), cv::Point(-1, -1), 10);
  cv::dilate(inside, outside, cv::Mat(), cv::Point(-1, -1), 10);
  outside = outside == 0;
  const double grey_per_db = 255.0 / p.dynamic_range_db;
  const double contrast_db = (cv::mean(image, outside)[0] - cv::mean(image, core)[0]) / grey_per_db;
  EXPECT_NEAR(contrast_db, 20.0, 2.5);  // log compression maps the echogenicity ratio to grey levels

  BModeParameters attenuating = noRim();
  attenuating.attenuation_db_per_m = 200.0;  // 2 dB/cm: 9.6 dB over the 48 mm depth
  hardware::simulated::BModeImager deep(nothing(), g, attenuating);
  const cv::Mat d = deep.image(Pose::identity(), 0);
  const double top = cv::mean(d(cv::Rect(0, 20, 640, 60)))[0], bottom = cv::mean(d(cv::Rect(0, 400, 640, 60)))[0];
  const double expected_db = 200.0 * (430 - 50) * g.spacing_y;  // centres of the two bands
  EXPECT_NEAR((top - bottom) / grey_per_db, expected_db, 1.0);
}

TEST(BModeImager, RejectsBadParameters) {
  const ImageGeometry g;
  BModeParameters p;
  p.psf_sigma_axial = 0.0;
  EXPECT_THROW(hardware::simulated::BModeImager(kBlob.field(), g, p), std::invalid_argument);
  p = {};
  p.scatterer_spacing = std::nan("");
  EXPECT_THROW(hardware::simulated::BModeImager(kBlob.field(), g, p), std::invalid_argument);
  p = {};
  p.inside_echogenicity = -1;
  EXPECT_THROW(hardware::simulated::BModeImager(kBlob.field(), g, p), std::invalid_argument);
  EXPECT_THROW(hardware::simulated::BModeImager(nullptr, g), std::invalid_argument);
  ImageGeometry bad = g;
  bad.spacing_y = -1;
  EXPECT_THROW(hardware::simulated::BModeImager(kBlob.field(), bad), std::invalid_argument);
  hardware::simulated::BModeImager probe(kBlob.field(), g);
  Pose nan_pose;
  nan_pose.rotation(0, 0) = std::nan("");
  EXPECT_THROW(probe.image(nan_pose, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::imaging
