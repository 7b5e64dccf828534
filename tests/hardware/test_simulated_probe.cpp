// The device lifecycle and the simulated probe driver: frames carry their stamp, sequence,
// geometry and the pose imaged at; no usable pose means no frame (NotReady, with the reason); only
// an active probe acquires; the image is the imager's at the source's pose, frame for frame.
#include "sonoservo/hardware/simulated/simulated_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/hardware/simulated/bmode_imager.hpp"
#include "sonoservo/imaging/phantom_field.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::hardware::simulated {
namespace {

std::shared_ptr<Imager> bmodeImager() {
  auto phantom = std::make_shared<phantom::Phantom>();
  phantom->add(phantom::makeEllipsoid({0.02, 0.015, 0.025}, Pose::identity()));
  ImageGeometry g;
  g.width_px = 160;
  g.height_px = 120;
  g.spacing_x = g.spacing_y = 4e-4;
  g.origin = {-0.032, -0.024};
  return std::make_shared<BModeImager>(std::make_shared<imaging::PhantomField>(phantom), g);
}

struct Source {
  PoseLookup next{Pose::identity(), {}};
  SimulatedProbe::PoseSource source() {
    return [this] { return next; };
  }
};

TEST(Device, TransitionsFollowTheLifecycleAndSayWhyNot) {
  Source pose;
  SimulatedProbe probe(bmodeImager(), pose.source());
  EXPECT_EQ(probe.deviceState(), DeviceState::Unconfigured);
  const Status early = probe.activate();
  ASSERT_FALSE(early.ok());
  EXPECT_NE(early.error.find("cannot activate a device that is unconfigured"), std::string::npos) << early.error;
  EXPECT_TRUE(probe.configure().ok());
  EXPECT_FALSE(probe.configure().ok());
  EXPECT_TRUE(probe.activate().ok());
  EXPECT_TRUE(probe.active());
  EXPECT_FALSE(probe.cleanup().ok()) << "cleanup only from inactive";
  EXPECT_TRUE(probe.deactivate().ok());
  EXPECT_TRUE(probe.cleanup().ok());
  EXPECT_EQ(probe.deviceState(), DeviceState::Unconfigured);
}

TEST(SimulatedProbe, FramesAreTheImagersAtTheSourcesPose) {
  Source pose;
  std::int64_t clock = 1'700'000'000'000'000'000;
  auto imager = bmodeImager();
  SimulatedProbe probe(imager, pose.source(), [&clock] { return clock += 40'000'000; });
  ASSERT_TRUE(probe.configure().ok());
  ASSERT_TRUE(probe.activate().ok());
  for (std::uint64_t i = 0; i < 3; ++i) {
    pose.next.world_T_probe = Pose::fromVector(std::array<double, 6>{0.001 * i, 0, 0, 0, 0.05 * i, 0});
    const Acquisition a = probe.acquire();
    ASSERT_EQ(a.outcome, Acquisition::Outcome::Frame) << a.problem;
    EXPECT_EQ(a.frame.sequence, i);
    EXPECT_EQ(a.frame.stamp_ns, 1'700'000'000'000'000'000 + 40'000'000 * static_cast<std::int64_t>(i + 1));
    EXPECT_EQ(a.frame.geometry.width_px, 160);
    ASSERT_TRUE(a.frame.world_T_probe);
    EXPECT_EQ(a.frame.world_T_probe->toVector(), pose.next.world_T_probe->toVector());
    const cv::Mat expected = imager->image(*pose.next.world_T_probe, i);
    EXPECT_EQ(cv::countNonZero(a.frame.image != expected), 0) << "frame " << i;
  }
  // configure again: the sequence (the speckle seed) starts over.
  ASSERT_TRUE(probe.deactivate().ok());
  ASSERT_TRUE(probe.cleanup().ok());
  ASSERT_TRUE(probe.configure().ok());
  ASSERT_TRUE(probe.activate().ok());
  EXPECT_EQ(probe.acquire().frame.sequence, 0u);
}

TEST(SimulatedProbe, NoUsablePoseMeansNoFrame) {
  Source pose;
  SimulatedProbe probe(bmodeImager(), pose.source());
  ASSERT_TRUE(probe.configure().ok());
  EXPECT_EQ(probe.acquire().outcome, Acquisition::Outcome::Failed) << "inactive probes do not acquire";
  ASSERT_TRUE(probe.activate().ok());
  pose.next = {std::nullopt, "pose 0.3 s old"};
  Acquisition a = probe.acquire();
  EXPECT_EQ(a.outcome, Acquisition::Outcome::NotReady);
  EXPECT_EQ(a.problem, "pose 0.3 s old");
  Pose nan_pose;
  nan_pose.translation.x() = NAN;
  pose.next = {nan_pose, {}};
  EXPECT_EQ(probe.acquire().outcome, Acquisition::Outcome::NotReady);
  Pose sheared;
  sheared.rotation(0, 1) = 0.5;
  pose.next = {sheared, {}};
  a = probe.acquire();
  EXPECT_EQ(a.outcome, Acquisition::Outcome::NotReady);
  EXPECT_NE(a.problem.find("rigid"), std::string::npos) << a.problem;
  pose.next = {Pose::identity(), {}};
  a = probe.acquire();
  ASSERT_EQ(a.outcome, Acquisition::Outcome::Frame);
  EXPECT_EQ(a.frame.sequence, 0u) << "frames without a pose consume no sequence number";
}

TEST(SimulatedProbe, NullImagerOrSourceIsRefused) {
  Source pose;
  EXPECT_THROW(SimulatedProbe(nullptr, pose.source()), std::invalid_argument);
  EXPECT_THROW(SimulatedProbe(bmodeImager(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::hardware::simulated
