// The body a simulated probe touches (contact_model.hpp): the wrench of the elastic tissue under the
// face against a direct quadrature of the line pressure, acoustic coupling of the images
// (coupled_imager.hpp), and the force/torque sensor's bias, noise and saturation (force_sensor.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/config/config_error.hpp"
#include "sonoservo/hardware/simulated/contact_model.hpp"
#include "sonoservo/hardware/simulated/coupled_imager.hpp"
#include "sonoservo/hardware/simulated/force_sensor.hpp"

namespace sonoservo::hardware::simulated {
namespace {

// Skin y = 0 of the world, body at y > 0 (outward normal -Y); the probe's Y looks into it.
config::ContactSettings skin(double stiffness = 1000.0, double damping = 0.0) {
  config::ContactSettings c;
  c.point = Eigen::Vector3d::Zero();
  c.normal = -Eigen::Vector3d::UnitY();
  c.stiffness = stiffness;
  c.damping = damping;
  c.face_width = 0.04;
  return c;
}

Pose probeAt(double depth, double roll_about_z = 0.0) {
  return Pose::fromVector(Vector6d((Vector6d() << 0.001, depth, -0.002, 0, 0, roll_about_z).finished()));
}

// The wrench of the face by the midpoint rule on n points: q(x) from the definition (depth and
// its rate at each face point from the pose and the twist), summed as forces and moments.
Wrench quadrature(const config::ContactSettings& c, const Pose& pose, const Twist& twist, int n) {
  Wrench w = Wrench::Zero();
  const double dx = c.face_width / n;
  const Eigen::Vector3d n_probe = pose.rotation.transpose() * c.normal;
  for (int i = 0; i < n; ++i) {
    const double x = -c.face_width / 2 + (i + 0.5) * dx;
    const Eigen::Vector3d local(x, 0, 0);
    const Eigen::Vector3d p = pose.transform(local);
    const Eigen::Vector3d v = pose.rotation * (twist.head<3>() + twist.tail<3>().cross(local));
    const double depth = -c.normal.dot(p - c.point), rate = -c.normal.dot(v);
    if (!(depth > 0)) continue;
    const double q = std::max(0.0, (c.stiffness * depth + c.damping * rate) / c.face_width);
    w.head<3>() += q * dx * n_probe;
    w.tail<3>() += local.cross(q * dx * n_probe);
  }
  return w;
}

TEST(ContactModel, AFacePressedFlatCarriesStiffnessTimesDepth) {
  const ContactModel body(skin(1000.0));
  const ContactState s = body.at(probeAt(0.003), Twist::Zero());
  EXPECT_TRUE(s.inContact());
  EXPECT_DOUBLE_EQ(s.penetration, 0.003);
  EXPECT_DOUBLE_EQ(s.coupled_from, -0.02);
  EXPECT_DOUBLE_EQ(s.coupled_to, 0.02);
  // Out of the body, along the outward normal: -Y of the probe.
  EXPECT_NEAR(s.wrench[1], -3.0, 1e-12);
  EXPECT_NEAR(s.wrench[0], 0.0, 1e-15);
  EXPECT_NEAR(s.wrench[2], 0.0, 1e-15);
  EXPECT_NEAR(s.wrench.tail<3>().norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.normalForce(), 3.0, 1e-12);
}

TEST(ContactModel, DampingAddsToTheForceWhileSinkingAndTissueNeverPulls) {
  const ContactModel body(skin(1000.0, 50.0));
  Twist sinking = Twist::Zero();
  sinking[1] = 0.01;  // m/s along the probe's Y, into the body
  EXPECT_NEAR(body.at(probeAt(0.003), sinking).wrench[1], -(3.0 + 0.5), 1e-12);
  Twist retracting = Twist::Zero();
  retracting[1] = -1.0;  // 50 N of damping against 3 N of springs: the face lifts off the tissue
  const ContactState s = body.at(probeAt(0.003), retracting);
  EXPECT_TRUE(s.inContact());
  EXPECT_EQ(s.wrench, Wrench::Zero());
}

TEST(ContactModel, ATiltedFaceTouchesInPartAndMatchesTheQuadrature) {
  const config::ContactSettings c = skin(800.0, 20.0);
  const ContactModel body(c);
  const Pose pose = Pose::fromVector(Vector6d((Vector6d() << 0.001, 0.001, 0.0, 0.05, -0.1, 0.1).finished()));
  Twist twist;
  twist << 0.002, 0.004, -0.001, 0.02, -0.03, 0.05;
  const ContactState s = body.at(pose, twist);
  ASSERT_TRUE(s.inContact());
  // The face's -x end is out of the body: the coupled part starts where it crosses the skin.
  EXPECT_GT(s.coupled_from, -0.02);
  EXPECT_NEAR(-c.normal.dot(pose.transform({s.coupled_from, 0, 0}) - c.point), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.coupled_to, 0.02);
  // Midpoint rule: the damping makes q jump where the face crosses the skin, so the error is about
  // dx times that jump (~2.5 N/m here): 2.5e-7 N on 200000 points.
  const Wrench reference = quadrature(c, pose, twist, 200000);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(s.wrench[i], reference[i], i < 3 ? 1e-6 : 2e-8) << "axis " << i;
  EXPECT_GT(s.wrench.tail<3>().norm(), 1e-3);  // off-centre contact has a moment about the origin
}

TEST(ContactModel, AboveTheSkinThereIsNoContactAndNoForce) {
  const ContactModel body(skin());
  const ContactState s = body.at(probeAt(-0.0005), Twist::Zero());
  EXPECT_FALSE(s.inContact());
  EXPECT_EQ(s.wrench, Wrench::Zero());
  EXPECT_DOUBLE_EQ(s.penetration, -0.0005);
}

TEST(ContactModel, BadSettingsAreRefused) {
  config::ContactSettings c = skin();
  c.normal = Eigen::Vector3d(0, 2, 0);
  EXPECT_THROW(ContactModel{c}, config::ConfigError);
  c = skin(-5.0);
  EXPECT_THROW(ContactModel{c}, config::ConfigError);
  c = skin(1000.0, std::nan(""));
  EXPECT_THROW(ContactModel{c}, config::ConfigError);
}

// A constant grey image that counts its calls.
class FlatImager : public Imager {
 public:
  explicit FlatImager(int* calls) : calls_(calls) {
    geometry_.width_px = 80;
    geometry_.height_px = 60;
    geometry_.spacing_x = geometry_.spacing_y = 5e-4;
    geometry_.origin = {-0.02, -0.015};  // centred on the face: the upper half is above it
  }
  ImageGeometry geometry() const override { return geometry_; }
  cv::Mat image(const Pose&, std::uint64_t) override {
    ++*calls_;
    return cv::Mat(geometry_.height_px, geometry_.width_px, CV_8UC1, cv::Scalar(128));
  }
  std::string name() const override { return "flat"; }

 private:
  int* calls_;
  ImageGeometry geometry_;
};

TEST(CoupledImager, ImagesOnlyTheTissueUnderTheTouchingFace) {
  int calls = 0;
  CoupledImager imager(std::make_unique<FlatImager>(&calls), skin(), 0);
  const ImageGeometry g = imager.geometry();
  // Flat at 2 mm: rows with y > -2 mm are in the tissue.
  const cv::Mat flat = imager.image(probeAt(0.002), 0);
  for (int row = 0; row < g.height_px; ++row) {
    const double y = g.pixelToProbe(0, row).y();
    if (std::abs(y + 0.002) < 1e-9) continue;  // on the skin
    EXPECT_EQ(flat.at<unsigned char>(row, 40), y > -0.002 ? 128 : 0) << "row " << row;
  }
  // Tilted about z: the face's -x end leaves the skin, and so do its columns.
  const Pose tilted = probeAt(0.001, 0.1);
  const cv::Mat image = imager.image(tilted, 1);
  const ContactState s = ContactModel(skin()).at(tilted, Twist::Zero());
  const int deep_row = g.height_px - 1;
  for (int col = 0; col < g.width_px; ++col) {
    const Eigen::Vector2d p = g.pixelToProbe(col, deep_row);
    EXPECT_EQ(image.at<unsigned char>(deep_row, col) == 128, p.x() >= s.coupled_from) << "col " << col;
    EXPECT_EQ(image.at<unsigned char>(deep_row, col) == 128, imager.imaged(tilted, p)) << "col " << col;
  }
  EXPECT_EQ(calls, 2);
  // Lifted off: silent, without imaging.
  const cv::Mat off = imager.image(probeAt(-0.001), 2);
  EXPECT_EQ(cv::countNonZero(off), 0);
  EXPECT_EQ(calls, 2);
}

TEST(ForceSensor, ReadsTruthPlusBiasAndNoiseOfTheGivenSpread) {
  config::ForceSensorSettings settings;
  settings.force_noise = 0.2;
  settings.torque_noise = 0.01;
  settings.bias << 0.5, -0.25, 0.1, 0.01, 0.0, -0.02;
  settings.seed = 7;
  const SimulatedForceSensor sensor(settings);
  Wrench truth;
  truth << 1.0, -3.0, 0.2, 0.05, -0.01, 0.0;
  const int n = 20000;
  Wrench sum = Wrench::Zero(), squares = Wrench::Zero();
  for (int k = 0; k < n; ++k) {
    const Wrench e = sensor.sample(truth, static_cast<std::uint64_t>(k)) - truth - settings.bias;
    sum += e;
    squares += e.cwiseProduct(e);
  }
  for (int i = 0; i < 6; ++i) {
    const double sigma = i < 3 ? settings.force_noise : settings.torque_noise;
    EXPECT_NEAR(sum[i] / n, 0.0, 4 * sigma / std::sqrt(n)) << "axis " << i;       // unbiased beyond the bias
    EXPECT_NEAR(std::sqrt(squares[i] / n), sigma, 0.03 * sigma) << "axis " << i;  // 3 %: ~6 standard errors
  }
  // Reproducible per sample, different between samples.
  EXPECT_EQ(sensor.sample(truth, 12345), sensor.sample(truth, 12345));
  EXPECT_NE(sensor.sample(truth, 12345), sensor.sample(truth, 12346));
  EXPECT_EQ(sensor.sampleIndex(0.12), 120U);
  EXPECT_EQ(sensor.sampleIndex(-1.0), 0U);
}

TEST(ForceSensor, SaturatesAtItsRangeAndNeverReadsNaN) {
  config::ForceSensorSettings settings;
  settings.force_noise = settings.torque_noise = 0.0;
  settings.force_range = 40.0;
  settings.torque_range = 2.0;
  const SimulatedForceSensor sensor(settings);
  Wrench truth;
  truth << 10.0, -75.0, 0.0, 0.0, 3.0, std::nan("");
  const Wrench s = sensor.sample(truth, 0);
  EXPECT_DOUBLE_EQ(s[0], 10.0);
  EXPECT_DOUBLE_EQ(s[1], -40.0);
  EXPECT_DOUBLE_EQ(s[4], 2.0);
  EXPECT_TRUE(s.allFinite());
  EXPECT_TRUE(sensor.saturated(s));
  EXPECT_FALSE(sensor.saturated(sensor.sample(Wrench::Constant(0.5), 1)));
  settings.force_noise = -1.0;
  EXPECT_THROW(SimulatedForceSensor{settings}, config::ConfigError);
}

}  // namespace
}  // namespace sonoservo::hardware::simulated
