// The perception components (imaging, segmentation, estimation) in a container on each vendor, fed
// real messages by a separate DDS participant: rates, accuracy against the exact sections and
// normals of the scenario's phantom, and the safe behaviour on bad input.
#include "graph_test_support.hpp"
#include "perception_truth.hpp"

#include <sonoservo/runtime/topic_tools.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <algorithm>
#include <numeric>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/sim/servo_simulation.hpp"
#include "sonoservo/perception/estimation_component.hpp"
#include "sonoservo/perception/graph_probe.hpp"
#include "sonoservo/pipeline/image_segmenter.hpp"
#include "sonoservo/perception/imaging_component.hpp"
#include "sonoservo/perception/segmentation_component.hpp"

#ifndef SONOSERVO_SCENARIOS_DIR
#error "SONOSERVO_SCENARIOS_DIR must name bringup/scenarios"
#endif

namespace sonoservo::test {
namespace {

using namespace std::chrono_literals;
namespace bi = builtin_interfaces::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;
using perception::EstimationComponent;
using perception::ImagingComponent;
using perception::SegmentationComponent;

const std::string kModelScenario = SONOSERVO_SCENARIOS_DIR "/ellipsoid_model_l1.yaml";
const std::string kCurvedLineScenario = SONOSERVO_SCENARIOS_DIR "/ellipsoid_curved_line.yaml";
const std::string kBModeScenario = SONOSERVO_SCENARIOS_DIR "/ellipsoid_model_l1_bmode.yaml";

class PerceptionComponents : public VendorTest {};

gm::PoseStamped_ poseMessage(const Pose& pose, const bi::Time_& stamp) {
  gm::PoseStamped_ m;
  m.header().stamp(stamp);
  m.header().frame_id("world");
  m.pose(graph::toPoseMsg(pose));
  return m;
}

so::Contour_ contourMessage(const std::vector<Eigen::Vector2d>& points, const bi::Time_& stamp,
                            std::uint32_t sequence) {
  so::Contour_ m;
  m.header().stamp(stamp);
  m.header().frame_id("probe");
  m.frame_sequence(sequence);
  m.section_id(0);
  m.points(graph::toPointMsgs(points));
  m.quality(1.0);
  return m;
}

bi::Time_ stampAt(int k) {  // distinct, recent stamps
  return graph::toTimeMsg(graph::WallClock::now() + std::chrono::microseconds(k));
}

TEST_P(PerceptionComponents, ImagingPublishes25HzImagesWithTheirPosesAndStopsOnAStalePose) {
  const int domain = graphTestDomain(4);
  runtime::Container container(containerOptions(GetParam(), domain, "imaging_rig"));
  auto& imaging = dynamic_cast<ImagingComponent&>(
      container.load({"imaging", "imaging", YAML::Load("{scenario: " + kModelScenario + "}"), false, {}}));
  auto peer = testTransport(GetParam(), domain, "imaging_peer");
  PeriodicWriter<gm::PoseStamped_> robot_pose(*peer, "rt/robot/probe_pose", runtime::qos::robotState());
  Collector<sm::Image_> images(*peer, "rt/probe/image", runtime::qos::image());
  Collector<gm::PoseStamped_> poses(*peer, "rt/probe/pose", runtime::qos::stream());
  container.configureAll();
  Collector<so::ImageGeometry_> geometry(*peer, "rt/probe/geometry", runtime::qos::latched());  // joins late: latched
  container.activateAll();
  EXPECT_EQ(imaging.probeName(), "binary");
  ASSERT_TRUE(waitUntil([&] { return robot_pose.matchedReaders() >= 1 && images.matchedWriters() >= 1; }));
  ASSERT_TRUE(waitUntil([&] { return geometry.size() >= 1; })) << "latched geometry not received";
  EXPECT_EQ(geometry.entries()[0].sample.width_px(), 640u);
  EXPECT_EQ(geometry.entries()[0].sample.height_px(), 480u);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(images.size(), 0u) << "an image without any probe pose";

  const Pose start = Pose::fromVector(std::array<double, 6>{0.006, -0.004, 0.012, 0.25, -0.45, 0.35});
  robot_pose.start(4000us, [&] { return poseMessage(start, graph::nowMsg()); });
  ASSERT_TRUE(waitUntil([&] { return images.size() >= 5; }));
  const runtime::RateStatistics rate =
      runtime::measureRate(*peer, "rt/probe/image", runtime::messageType<sm::Image_>(), 2000ms);
  std::printf("imaging (%s): %.2f Hz over %zu images, period %.1f..%.1f ms\n", vendorLabel(GetParam()).c_str(),
              rate.rateHz, rate.samples, rate.minPeriod * 1e3, rate.maxPeriod * 1e3);
  EXPECT_NEAR(rate.rateHz, 25.0, 2.5);

  // Each image: mono8 640x480 with the section in it, a sequence number, and a pose with its stamp.
  const auto got_images = images.entries();
  const auto got_poses = poses.entries();
  std::optional<std::uint32_t> previous;
  int matched = 0;
  for (const auto& entry : got_images) {
    const sm::Image_& image = entry.sample;
    ASSERT_EQ(image.encoding(), "mono8");
    ASSERT_EQ(image.width(), 640u);
    ASSERT_EQ(image.data().size(), 640u * 480u);
    const auto sequence = graph::parseFrameSequence(image.header().frame_id());
    ASSERT_TRUE(sequence) << image.header().frame_id();
    if (previous) {
      EXPECT_GT(*sequence, *previous);
    }
    previous = sequence;
    for (const auto& p : got_poses)
      if (graph::sameStamp(p.sample.header().stamp(), image.header().stamp())) {
        ++matched;
        EXPECT_LT(positionDistance(graph::fromPoseMsg(p.sample.pose()), start), 1e-12);
      }
  }
  EXPECT_GE(matched, static_cast<int>(got_images.size()) - 1) << "images without a probe/pose of the same stamp";
  const auto dark = std::count(got_images.back().sample.data().begin(), got_images.back().sample.data().end(), 0);
  EXPECT_GT(dark, 10000) << "the section is missing from the binary image";

  // Stale pose: the robot stops publishing; imaging stops within pose_timeout (+ a frame).
  robot_pose.stop();
  std::this_thread::sleep_for(300ms);
  const std::size_t before = images.size();
  const auto stale_before = imaging.staleFrames();
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(images.size(), before) << "images published on a stale pose";
  EXPECT_GE(imaging.staleFrames() - stale_before, 10u);
}

TEST_P(PerceptionComponents, SegmentationContourMatchesTheExactSectionAndRejectsBadImages) {
  const int domain = graphTestDomain(5);
  PhantomTruth truth(kModelScenario);
  runtime::Container container(containerOptions(GetParam(), domain, "segmentation_rig"));
  auto& segmentation = dynamic_cast<SegmentationComponent&>(
      container.load({"segmentation", "segmentation", YAML::Load("{scenario: " + kModelScenario + "}"), false, {}}));
  auto peer = testTransport(GetParam(), domain, "segmentation_peer");
  PeriodicWriter<so::ImageGeometry_> geometry(*peer, "rt/probe/geometry", runtime::qos::latched());
  PeriodicWriter<sm::Image_> images(*peer, "rt/probe/image", runtime::qos::image());
  Collector<so::Contour_> contours(*peer, "rt/segmentation/contour", runtime::qos::stream());
  geometry.writeOnce(truth.geometryMessage());
  container.configureAll();
  container.activateAll();
  ASSERT_TRUE(waitUntil([&] { return images.matchedReaders() >= 1 && contours.matchedWriters() >= 1; }));
  std::this_thread::sleep_for(200ms);  // the latched geometry reaches the component

  const std::vector<Pose> poses = {Pose::fromVector(std::array<double, 6>{0.006, -0.004, 0.012, 0.25, -0.45, 0.35}),
                                   Pose::fromVector(std::array<double, 6>{-0.002, 0.003, 0.004, -0.15, 0.2, -0.2}),
                                   Pose::fromVector(std::array<double, 6>{0.001, 0.002, -0.01, 0.6, 0.1, 0.3})};
  const double pixel = truth.probe.geometry().spacing_x;
  for (std::uint32_t k = 0; k < poses.size(); ++k) {
    const bi::Time_ stamp = stampAt(static_cast<int>(k));
    contours.clear();
    images.writeOnce(truth.imageMessage(poses[k], 100 + k, stamp));
    ASSERT_TRUE(waitUntil([&] { return contours.size() >= 1; })) << "no contour for frame " << k;
    const so::Contour_ c = contours.entries()[0].sample;
    EXPECT_EQ(c.frame_sequence(), 100 + k);
    EXPECT_TRUE(graph::sameStamp(c.header().stamp(), stamp));
    EXPECT_EQ(c.section_id(), 0u);
    EXPECT_GT(c.quality(), 0.5);
    const std::vector<Eigen::Vector2d> points = graph::fromPointMsgs(c.points());
    EXPECT_EQ(points.size(), 400u);
    EXPECT_GT(signedArea(points), 0.0) << "not counter-clockwise";
    const Contour exact = truth.exactSection(poses[k]);
    double sum = 0, worst = 0;
    for (const auto& p : points) {
      const double d = distanceToPolygon(p, exact.points) / pixel;
      sum += d;
      worst = std::max(worst, d);
    }
    const double area_error = std::abs(signedArea(points) / signedArea(exact.points) - 1.0);
    std::printf("segmentation frame %u: mean %.3f px, max %.3f px, area %.3f %%\n", k, sum / points.size(), worst,
                area_error * 100);
    EXPECT_LT(sum / points.size(), 0.3) << "mean distance to the exact section (pixels)";
    EXPECT_LT(worst, 1.0) << "max distance to the exact section (pixels)";
    EXPECT_LT(area_error, 0.005);
  }

  // Bad images: no contour, each counted. Sent one at a time (the image stream keeps the last only).
  contours.clear();
  auto sendAndWait = [&](const sm::Image_& image, const std::function<std::uint64_t()>& counter) {
    const std::uint64_t before = counter();
    images.writeOnce(image);
    return waitUntil([&] { return counter() > before; }, 5s);
  };
  auto rejected = [&] { return segmentation.rejectedImages(); };
  sm::Image_ rgb = truth.imageMessage(poses[0], 1, stampAt(10));
  rgb.encoding("rgb8");
  EXPECT_TRUE(sendAndWait(rgb, rejected)) << "rgb8 image not rejected";
  sm::Image_ small;
  small.encoding("mono8");
  small.width(320);
  small.height(240);
  small.step(320);
  small.data().assign(320 * 240, 255);
  EXPECT_TRUE(sendAndWait(small, rejected)) << "wrong-size image not rejected";
  sm::Image_ empty;
  empty.encoding("mono8");
  EXPECT_TRUE(sendAndWait(empty, rejected)) << "empty image not rejected";
  sm::Image_ truncated = truth.imageMessage(poses[0], 2, stampAt(11));
  truncated.data().resize(1000);
  EXPECT_TRUE(sendAndWait(truncated, rejected)) << "truncated image not rejected";
  sm::Image_ blank = truth.imageMessage(poses[0], 3, stampAt(12));
  std::fill(blank.data().begin(), blank.data().end(), 255);
  EXPECT_TRUE(sendAndWait(blank, [&] { return segmentation.framesWithoutObject(); }))
      << "object found in a blank image";
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(contours.size(), 0u) << "a contour from a bad image";
  // And the pipe still works afterwards.
  images.writeOnce(truth.imageMessage(poses[1], 4, stampAt(13)));
  EXPECT_TRUE(waitUntil([&] { return contours.size() >= 1; }));
}

struct EstimationRig {
  EstimationRig(runtime::Vendor vendor, int domainIndex, const std::string& scenario)
      : container(containerOptions(vendor, graphTestDomain(domainIndex), "estimation_rig")),
        estimation(dynamic_cast<EstimationComponent&>(
            container.load({"estimation", "estimation", YAML::Load("{scenario: " + scenario + "}"), false, {}}))),
        peer(testTransport(vendor, graphTestDomain(domainIndex), "estimation_peer")),
        poses(*peer, "rt/probe/pose", runtime::qos::stream()),
        contours(*peer, "rt/segmentation/contour", runtime::qos::stream()),
        normals(*peer, "rt/estimation/normals", runtime::qos::stream()) {
    container.configureAll();
    container.activateAll();
  }
  bool connected() const {
    return poses.matchedReaders() >= 1 && contours.matchedReaders() >= 1 && normals.matchedWriters() >= 1;
  }
  std::uint64_t handled() const {
    return estimation.normalsPublished() + estimation.warmingUpFrames() + estimation.faultFrames() +
           estimation.rejectedContours();
  }
  /// Sends one frame (pose then contour, or the other way round) and waits until it is handled.
  bool frame(const Pose& pose, const std::vector<Eigen::Vector2d>& points, std::uint32_t sequence,
             bool contour_first = false, double quality = 1.0) {
    const bi::Time_ stamp = stampAt(static_cast<int>(sequence));
    const std::uint64_t before = handled();
    so::Contour_ c = contourMessage(points, stamp, sequence);
    c.quality(quality);
    if (contour_first) contours.writeOnce(c);
    poses.writeOnce(poseMessage(pose, stamp));
    if (!contour_first) contours.writeOnce(c);
    return waitUntil([&] { return handled() > before; }, 5s);
  }

  runtime::Container container;
  EstimationComponent& estimation;
  std::unique_ptr<runtime::Transport> peer;
  PeriodicWriter<gm::PoseStamped_> poses;
  PeriodicWriter<so::Contour_> contours;
  Collector<so::NormalField_> normals;
};

TEST_P(PerceptionComponents, EstimationModelNormalsAreThePhantomsAndBadContoursAreRejected) {
  PhantomTruth truth(kModelScenario);
  EstimationRig rig(GetParam(), 6, kModelScenario);
  ASSERT_TRUE(waitUntil([&] { return rig.connected(); }));
  EXPECT_EQ(rig.estimation.method(), "model");
  const std::vector<Pose> poses = {Pose::fromVector(std::array<double, 6>{0.006, -0.004, 0.012, 0.25, -0.45, 0.35}),
                                   Pose::fromVector(std::array<double, 6>{-0.002, 0.003, 0.004, -0.15, 0.2, -0.2})};
  for (std::uint32_t k = 0; k < 4; ++k) {
    const Pose& pose = poses[k % 2];
    const Contour exact = truth.exactSection(pose, 400);  // with the slicer's own exact normals
    rig.normals.clear();
    ASSERT_TRUE(rig.frame(pose, exact.points, k, /*contour_first=*/k >= 2)) << "frame " << k;
    ASSERT_TRUE(waitUntil([&] { return rig.normals.size() >= 1; }));
    const so::NormalField_ n = rig.normals.entries()[0].sample;
    EXPECT_EQ(n.frame_sequence(), k);
    ASSERT_EQ(n.points().size(), exact.points.size());
    ASSERT_EQ(n.normals().size(), exact.points.size());
    double worst = 0;
    for (std::size_t i = 0; i < exact.points.size(); ++i) {
      EXPECT_EQ(n.points()[i].x(), exact.points[i].x());
      worst = std::max(worst, angleDeg(graph::fromVectorMsgs(n.normals())[i], exact.normals[i]));
    }
    EXPECT_LT(worst, 1e-6) << "degrees between the published and the slicer's normals";
  }
  // Bad contours: self-intersecting, NaN, quality 0 -> no normals, counted.
  std::vector<Eigen::Vector2d> crossed = truth.exactSection(poses[0], 400).points;
  std::swap(crossed[10], crossed[200]);
  std::vector<Eigen::Vector2d> nan_points = truth.exactSection(poses[0], 400).points;
  nan_points[5].x() = std::nan("");
  rig.normals.clear();
  ASSERT_TRUE(rig.frame(poses[0], crossed, 10));
  ASSERT_TRUE(rig.frame(poses[0], nan_points, 11));
  ASSERT_TRUE(rig.frame(poses[0], truth.exactSection(poses[0], 400).points, 12, false, /*quality=*/0.0));
  ASSERT_TRUE(rig.frame(poses[0], {{0, 0}, {0.01, 0}}, 13));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(rig.estimation.rejectedContours(), 4u);
  EXPECT_EQ(rig.normals.size(), 0u) << "normals published for a bad contour";
}

TEST_P(PerceptionComponents, EstimationModelFreeNormalsConvergeOnAMovingProbe) {
  PhantomTruth truth(kCurvedLineScenario);
  EstimationRig rig(GetParam(), 7, kCurvedLineScenario);
  ASSERT_TRUE(waitUntil([&] { return rig.connected(); }));
  EXPECT_EQ(rig.estimation.method(), "curved_line");
  Twist excitation;
  excitation << -0.004, 0.002, -0.003, 0.05, -0.04, 0.03;
  Pose pose = truth.scenario->world.start_pose;
  const int frames = 60;
  std::vector<double> mean_errors;
  for (int k = 0; k < frames; ++k) {
    ASSERT_TRUE(rig.frame(pose, truth.exactSection(pose, 400).points, static_cast<std::uint32_t>(k))) << k;
    pose = applyBodyTwist(pose, excitation, 0.04);
  }
  ASSERT_TRUE(waitUntil([&] { return rig.normals.size() >= static_cast<std::size_t>(frames); }));
  EXPECT_GE(rig.estimation.warmingUpFrames(), 15u) << "the start-up";
  EXPECT_EQ(rig.estimation.faultFrames(), 0u);
  // Every frame gets a field; those of the start-up say so (provisional normals).
  std::size_t flagged = 0;
  for (const auto& entry : rig.normals.entries()) flagged += entry.sample.warming_up() ? 1 : 0;
  EXPECT_EQ(flagged, rig.estimation.warmingUpFrames());
  // Compare each trusted field with the true normals at its own points (the contour's) and pose.
  Pose replay = truth.scenario->world.start_pose;
  std::vector<Pose> frame_poses;
  for (int k = 0; k < frames; ++k, replay = applyBodyTwist(replay, excitation, 0.04)) frame_poses.push_back(replay);
  for (const auto& entry : rig.normals.entries()) {
    const so::NormalField_& n = entry.sample;
    if (n.warming_up()) continue;
    ASSERT_EQ(n.points().size(), 400u);
    ASSERT_EQ(n.normals().size(), 400u);
    const auto points = graph::fromPointMsgs(n.points());
    const auto estimated = graph::fromVectorMsgs(n.normals());
    const auto exact = phantom::normalsAt(truth.scenario->world.phantom, frame_poses[n.frame_sequence()], points);
    double sum = 0;
    for (std::size_t i = 0; i < points.size(); ++i) sum += angleDeg(estimated[i], exact[i]);
    mean_errors.push_back(sum / points.size());
  }
  ASSERT_GE(mean_errors.size(), 30u);
  const double worst = *std::max_element(mean_errors.begin(), mean_errors.end());
  std::printf("model-free normals (%s): mean error first %.3f deg, last %.3f deg, worst %.3f deg over %zu fields\n",
              vendorLabel(GetParam()).c_str(), mean_errors.front(), mean_errors.back(), worst, mean_errors.size());
  // Accurate from the end of the start-up on (noise-free contours).
  EXPECT_LT(worst, 1.0) << "degrees, mean over the points of one field";
  EXPECT_LT(mean_errors.back(), 0.5) << "degrees, after " << frames << " frames";
}

// A probe whose frames carry no pose: the estimation takes the robot's own state stream and
// interpolates it at each contour's acquisition stamp (pose_source robot).
TEST_P(PerceptionComponents, EstimationInterpolatesTheRobotsPosesForFramesThatCarryNone) {
  PhantomTruth truth(kModelScenario);
  const int domain = graphTestDomain(3);
  runtime::Container container(containerOptions(GetParam(), domain, "estimation_robot_rig"));
  auto& estimation = dynamic_cast<EstimationComponent&>(
      container.load({"estimation",
                      "estimation",
                      YAML::Load("{scenario: " + kModelScenario + ", pose_source: robot, max_pose_gap: 0.005}"),
                      false,
                      {}}));
  container.configureAll();
  container.activateAll();
  auto peer = testTransport(GetParam(), domain, "estimation_robot_peer");
  PeriodicWriter<gm::PoseStamped_> robot(*peer, "rt/robot/probe_pose", runtime::qos::robotState());
  PeriodicWriter<so::Contour_> contours(*peer, "rt/segmentation/contour", runtime::qos::stream());
  Collector<so::NormalField_> normals(*peer, "rt/estimation/normals", runtime::qos::stream());
  ASSERT_TRUE(waitUntil(
      [&] { return robot.matchedReaders() >= 1 && contours.matchedReaders() >= 1 && normals.matchedWriters() >= 1; }));
  // A fast screw motion (0.7 rad/s): between two 2 ms robot samples the probe turns by 0.08 deg, so
  // the nearest sample would be off by up to 0.04 deg where interpolation is within 1e-5 deg.
  const Pose start = Pose::fromVector(std::array<double, 6>{0.004, -0.002, 0.006, 0.2, -0.3, 0.25});
  Twist xi;
  xi << 0.01, -0.004, 0.006, 0.6, -0.3, 0.2;
  const auto t0 = graph::WallClock::now();
  auto poseAt = [&](double t) { return applyBodyTwist(start, xi, t); };
  auto stampOf = [&](double t) {
    return graph::toTimeMsg(t0 + std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(t * 1e9))));
  };
  auto sendRobot = [&](double t) {
    gm::PoseStamped_ m;
    m.header().stamp(stampOf(t));
    m.header().frame_id("world");
    m.pose(graph::toPoseMsg(poseAt(t)));
    // robotState is best effort, depth 1, as a robot streams it: one sample at a time, resent if lost.
    const std::uint64_t before = estimation.posesReceived();
    for (int attempt = 0; attempt < 5 && estimation.posesReceived() == before; ++attempt) {
      robot.writeOnce(m);
      waitUntil([&] { return estimation.posesReceived() > before; }, 200ms);
    }
  };
  auto sendContour = [&](double t, std::uint32_t sequence) {
    contours.writeOnce(contourMessage(truth.exactSection(poseAt(t), 400).points, stampOf(t), sequence));
  };
  auto worstErrorDeg = [&](const so::NormalField_& n, double t) {
    const auto points = graph::fromPointMsgs(n.points());
    const auto exact = phantom::normalsAt(truth.scenario->world.phantom, poseAt(t), points);
    double worst = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      worst = std::max(worst, angleDeg(graph::fromVectorMsgs(n.normals())[i], exact[i]));
    return worst;
  };
  for (int k = 0; k <= 10; ++k) sendRobot(k * 0.002);
  // Between samples 6 and 7, off-centre.
  sendContour(0.0133, 1);
  ASSERT_TRUE(waitUntil([&] { return normals.size() >= 1; }));
  const double interpolated = worstErrorDeg(normals.entries()[0].sample, 0.0133);
  EXPECT_LT(interpolated, 1e-5) << "deg (measured 4.5e-6: the quaternion's rounding)";
  EXPECT_GT(worstErrorDeg(normals.entries()[0].sample, 0.014), 0.01) << "the nearest robot sample's pose was used";
  // A contour newer than every robot pose waits for the next one, then is processed.
  sendContour(0.0215, 2);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(normals.size(), 1u) << "extrapolated past the newest robot pose";
  sendRobot(0.022);
  ASSERT_TRUE(waitUntil([&] { return normals.size() >= 2; }));
  EXPECT_LT(worstErrorDeg(normals.entries()[1].sample, 0.0215), 1e-5) << "deg";
  // Robot poses further apart than max_pose_gap are not bridged.
  sendRobot(0.030);
  sendContour(0.026, 3);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(normals.size(), 2u) << "interpolated across an 8 ms gap (max_pose_gap 5 ms)";
  EXPECT_EQ(estimation.normalsPublished(), 2u);
  std::printf("robot-pose interpolation (%s): worst normal error %.2e deg\n", vendorLabel(GetParam()).c_str(),
              interpolated);
}

TEST_P(PerceptionComponents, ChainInOneContainerPublishesNormalsAtFrameRate) {
  // sim_robot -> imaging -> segmentation -> estimation, in-process, robot at the scenario start.
  const int domain = graphTestDomain(8);
  PhantomTruth truth(kModelScenario);
  runtime::Container container(containerOptions(GetParam(), domain, "perception_chain"));
  const YAML::Node parameters = YAML::Load("{scenario: " + kModelScenario + "}");
  container.load({"sim_robot", "robot", parameters, true, {}});
  auto& imaging = dynamic_cast<ImagingComponent&>(container.load({"imaging", "imaging", parameters}));
  auto& segmentation =
      dynamic_cast<SegmentationComponent&>(container.load({"segmentation", "segmentation", parameters}));
  auto& estimation = dynamic_cast<EstimationComponent&>(container.load({"estimation", "estimation", parameters}));
  auto peer = testTransport(GetParam(), domain, "chain_peer");
  Collector<so::NormalField_> normals(*peer, "rt/estimation/normals", runtime::qos::stream());
  container.configureAll();
  container.activateAll();
  ASSERT_TRUE(waitUntil([&] { return normals.size() >= 5; }));
  normals.clear();
  std::this_thread::sleep_for(2000ms);
  const auto got = normals.entries();
  ASSERT_GE(got.size(), 2u);
  const double span = std::chrono::duration<double>(got.back().arrival - got.front().arrival).count();
  const double rate = (got.size() - 1) / span;
  const std::uint32_t first_sequence = got.front().sample.frame_sequence(),
                      last_sequence = got.back().sample.frame_sequence();
  const double frames_in_window = last_sequence - first_sequence + 1.0;
  std::printf("chain (%s): normals at %.2f Hz; %zu normal fields for %.0f frames imaged in the window\n",
              vendorLabel(GetParam()).c_str(), rate, got.size(), frames_in_window);
  std::printf("  totals: imaged %llu, segmented %llu, contours %llu, normals %llu, unmatched %llu\n",
              (unsigned long long)imaging.framesPublished(), (unsigned long long)segmentation.framesSegmented(),
              (unsigned long long)segmentation.contoursPublished(), (unsigned long long)estimation.normalsPublished(),
              (unsigned long long)estimation.unmatchedContours());
  // The image stream keeps the latest frame only: when the machine is loaded, segmentation may skip
  // a frame (by design); after segmentation nothing may be lost (the contour and pose streams are
  // reliable and matched by stamp). The 25 Hz itself is the imaging test's; here only a sanity bound.
  EXPECT_GE(got.size(), 0.75 * frames_in_window) << "frames lost between imaging and estimation";
  EXPECT_GE(estimation.normalsPublished() + 1, segmentation.contoursPublished()) << "contours lost after segmentation";
  EXPECT_GT(rate, 10.0);
  const Contour exact = truth.exactSection(truth.scenario->world.start_pose);
  const so::NormalField_& n = got.back().sample;
  const auto points = graph::fromPointMsgs(n.points());
  const auto estimated = graph::fromVectorMsgs(n.normals());
  double distance = 0, angle = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    distance += distanceToPolygon(points[i], exact.points);
    std::size_t nearest = 0;
    for (std::size_t j = 1; j < exact.points.size(); ++j)
      if ((exact.points[j] - points[i]).squaredNorm() < (exact.points[nearest] - points[i]).squaredNorm()) nearest = j;
    angle += angleDeg(estimated[i], exact.normals[nearest]);
  }
  EXPECT_LT(distance / points.size(), 0.05e-3) << "m, segmented points vs the exact section";
  EXPECT_LT(angle / points.size(), 1.0) << "deg, normals vs the exact section's";
  for (std::size_t i = 1; i < got.size(); ++i)
    EXPECT_GT(got[i].sample.frame_sequence(), got[i - 1].sample.frame_sequence());
  EXPECT_EQ(estimation.unmatchedContours(), 0u);
}

TEST_P(PerceptionComponents, SnakeSegmentationTracksTheSectionInBModeImages) {
  // sim_robot -> imaging (B-mode probe) -> segmentation (polar snake), in-process.
  const int domain = graphTestDomain(9);
  PhantomTruth truth(kBModeScenario);
  runtime::Container container(containerOptions(GetParam(), domain, "bmode_chain"));
  const YAML::Node parameters = YAML::Load("{scenario: " + kBModeScenario + "}");
  container.load({"sim_robot", "robot", parameters, true, {}});
  auto& imaging = dynamic_cast<ImagingComponent&>(container.load({"imaging", "imaging", parameters}));
  auto& segmentation =
      dynamic_cast<SegmentationComponent&>(container.load({"segmentation", "segmentation", parameters}));
  auto peer = testTransport(GetParam(), domain, "bmode_peer");
  Collector<so::Contour_> contours(*peer, "rt/segmentation/contour", runtime::qos::stream());
  container.configureAll();
  container.activateAll();
  EXPECT_EQ(imaging.probeName(), "bmode");
  EXPECT_EQ(segmentation.method(), "snake");
  ASSERT_TRUE(waitUntil([&] { return contours.size() >= 3; }));
  contours.clear();
  std::this_thread::sleep_for(1000ms);
  const auto got = contours.entries();
  // A B-mode frame costs ~10 ms of rendering: on a loaded 2-core machine fewer than 25 come per
  // second (the rate is the imaging test's subject); here the snake must keep tracking.
  EXPECT_GE(got.size(), 5u) << "contours in 1 s";
  ASSERT_FALSE(got.empty());
  const Contour exact = truth.exactSection(truth.scenario->world.start_pose);
  const auto points = graph::fromPointMsgs(got.back().sample.points());
  double sum = 0;
  for (const auto& p : points) sum += distanceToPolygon(p, exact.points);
  std::printf("snake (%s): %zu contours in 1 s, mean distance to the exact section %.3f mm\n",
              vendorLabel(GetParam()).c_str(), got.size(), sum / points.size() * 1e3);
  EXPECT_LT(sum / points.size(), 0.5e-3) << "m";
}

// The DDS-free probe + segmenter the components run (and the mission uses to capture s*).
TEST(GraphPerceptionCore, ProbeAndSegmenterGiveTheExactSectionAtATargetPose) {
  PhantomTruth truth(kModelScenario);
  const auto probe = perception::makeGraphImager(*truth.scenario);
  EXPECT_EQ(probe->name(), "binary");
  EXPECT_DOUBLE_EQ(probe->geometry().spacing_x, 1.6e-4) << "the geometry fitted to the ellipsoid sections";
  pipeline::ImageSegmenter segmenter(probe->geometry(), pipeline::segmenterSettingsFor(*truth.scenario), nullptr);
  const Pose target = truth.scenario->targets.front().pose;
  const auto sections = segmenter.segment(probe->image(target, 0));
  ASSERT_EQ(sections.size(), 1u);
  const Contour exact = truth.exactSection(target);
  double sum = 0;
  for (const auto& p : sections[0].contour.points) sum += distanceToPolygon(p, exact.points);
  EXPECT_LT(sum / sections[0].contour.points.size(), 0.05e-3);
  EXPECT_THROW(segmenter.segment(cv::Mat(10, 10, CV_8UC1, cv::Scalar(255))), imaging::InvalidImage);
  EXPECT_TRUE(
      segmenter.segment(cv::Mat(probe->geometry().height_px, probe->geometry().width_px, CV_8UC1, cv::Scalar(255)))
          .empty());
  EXPECT_FALSE(segmenter.lastProblem().empty());
}

// The graph's probe + segmenter give exactly the contours of `sonoservo sim`'s binary sensor.
TEST(GraphPerceptionCore, BinaryContoursAreTheSimulatorsOnAnImagingScenario) {
  imaging_sim::registerImagingModes();
  estimation_sim::registerNormalSources();  // the scenario is model-free
  const config::Scenario scenario =
      config::loadScenarioFile(SONOSERVO_SCENARIOS_DIR "/binary_curved_line_6features.yaml");
  sim::Perception sim_perception = sim::makeDefaultPerception(scenario);
  const auto probe = perception::makeGraphImager(scenario);
  pipeline::ImageSegmenter segmenter(probe->geometry(), pipeline::segmenterSettingsFor(scenario),
                                     &scenario.world.phantom);
  for (const Pose& pose : {scenario.world.start_pose, scenario.targets.front().pose}) {
    const std::vector<Contour> expected = sim_perception.sensor->capture(pose, std::nullopt);
    const auto got = segmenter.segment(probe->image(pose, 0), pose);
    ASSERT_EQ(got.size(), std::min<std::size_t>(expected.size(), scenario.servo.sections));
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].contour.points.size(), expected[i].points.size());
      for (std::size_t k = 0; k < expected[i].points.size(); ++k)
        ASSERT_LT((got[i].contour.points[k] - expected[i].points[k]).norm(), 1e-15)
            << "section " << i << " point " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Vendors, PerceptionComponents,
                         ::testing::Values(runtime::Vendor::FastDds, runtime::Vendor::CycloneDds), vendorParamName);

}  // namespace
}  // namespace sonoservo::test
