#include "sonoservo/perception/imaging_component.hpp"

#include <sonoservo/runtime/component_registry.hpp>

#include <cmath>
#include <cstring>

#include "scenario_source.hpp"
#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/hardware/simulated/simulated_probe.hpp"
#include "sonoservo/perception/graph_probe.hpp"

namespace sonoservo::perception {

namespace gm = geometry_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;

ImagingComponent::ImagingComponent(const runtime::ComponentOptions& options)
    : Component(options),
      scenario_path_(options.parameters.declare<std::string>("scenario", "", runtime::check::notEmpty())),
      rate_(options.parameters.declare<double>("rate", 25.0, runtime::check::inRange(0.1, 1000.0))),
      pose_timeout_(options.parameters.declare<double>("pose_timeout", 0.1, runtime::check::positive<double>())),
      max_future_stamp_(options.parameters.declare<double>("max_future_stamp", graph::kDefaultMaxFutureStamp,
                                                           runtime::check::positive<double>())),
      image_(context().createPublisher<sm::Image_>("probe/image", runtime::qos::image())),
      pose_(context().createPublisher<gm::PoseStamped_>("probe/pose", runtime::qos::stream())),
      geometry_(context().createPublisher<so::ImageGeometry_>("probe/geometry", runtime::qos::latched(),
                                                              runtime::PublishWhen::Always)),
      probe_pose_(context().createSubscription<gm::PoseStamped_>(
          "robot/probe_pose", runtime::qos::robotState(),
          [this](const std::shared_ptr<const gm::PoseStamped_>& pose) { onProbePose(*pose); })),
      true_pose_(context().createSubscription<gm::PoseStamped_>(
          "sim/probe_pose", runtime::qos::robotState(),
          [this](const std::shared_ptr<const gm::PoseStamped_>& pose) { latest_true_pose_ = *pose; })) {}

ImagingComponent::~ImagingComponent() = default;

std::string ImagingComponent::probeName() const { return probe_ ? probe_->name() : "none"; }

void ImagingComponent::onConfigure() {
  scenario_ = loadScenarioParameter(name(), scenario_path_,
                                    config::ScenarioPart::Whole);  // kept: the imager points to its phantom
  image_at_truth_ = scenario_->world.flange_T_probe.toVector() != scenario_->servo.flange_T_probe.toVector();
  try {
    probe_ = std::make_unique<hardware::simulated::SimulatedProbe>(makeGraphImager(*scenario_),
                                                                   [this] { return latestPose(); });
  } catch (const std::exception& e) {
    throw runtime::ParameterError("component '" + name() + "': parameter 'scenario': " + e.what());
  }
  if (const hardware::Status s = probe_->configure(); !s.ok())
    throw std::runtime_error("component '" + name() + "': " + s.error);
  publishGeometry();
  const ImageGeometry g = probe_->geometry();
  logger().info(probe_->name() + " probe, " + std::to_string(g.width_px) + "x" + std::to_string(g.height_px) +
                " pixels of " + std::to_string(g.spacing_x * 1e3) + " mm at " + std::to_string(rate_) + " Hz");
}

void ImagingComponent::publishGeometry() {
  const ImageGeometry g = probe_->geometry();
  so::ImageGeometry_ msg;
  msg.header().stamp(graph::nowMsg());
  msg.header().frame_id("probe");
  msg.width_px(static_cast<uint32_t>(g.width_px));
  msg.height_px(static_cast<uint32_t>(g.height_px));
  msg.spacing_x(g.spacing_x);
  msg.spacing_y(g.spacing_y);
  msg.origin_x(g.origin.x());
  msg.origin_y(g.origin.y());
  msg.width(g.width());
  msg.depth(g.depth());
  msg.probe_kind(g.kind == ProbeKind::Convex ? sonoservo_msgs::msg::ImageGeometry_Constants::PROBE_CONVEX
                                             : sonoservo_msgs::msg::ImageGeometry_Constants::PROBE_LINEAR);
  geometry_.publish(msg);
}

// The executor runs a due timer before queued work. A frame that takes longer than the period
// (a B-mode render on a loaded machine) would then starve the pose subscription, and the pose would
// look stale only because it was never delivered. So the timer only queues the frame behind the
// deliveries already waiting (at most one frame queued).
void ImagingComponent::onActivate() {
  if (const hardware::Status s = probe_->activate(); !s.ok())
    throw std::runtime_error("component '" + name() + "': " + s.error);
  timer_ = context().createTimer(std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / rate_)), [this] {
    if (frame_queued_) return;
    frame_queued_ = true;
    context().executor().post([this] {
      frame_queued_ = false;
      if (isActive()) tick();
    });
  });
}

void ImagingComponent::onDeactivate() {
  timer_.cancel();
  probe_->deactivate();
}

void ImagingComponent::onCleanup() {
  probe_->cleanup();
  probe_.reset();
}

void ImagingComponent::onProbePose(const gm::PoseStamped_& pose) { latest_pose_ = pose; }

hardware::simulated::PoseLookup ImagingComponent::latestPose() const {
  return image_at_truth_ ? lookup(latest_true_pose_, "sim/probe_pose") : lookup(latest_pose_, "robot/probe_pose");
}

hardware::simulated::PoseLookup ImagingComponent::lookup(const std::optional<gm::PoseStamped_>& sample,
                                                         const char* topic) const {
  if (!sample) return {std::nullopt, std::string("no probe pose yet on ") + topic};
  if (const auto problem = graph::stampProblem(sample->header().stamp(), pose_timeout_, max_future_stamp_))
    return {std::nullopt, *problem};
  try {
    return {graph::fromPoseMsg(sample->pose()), {}};
  } catch (const std::invalid_argument& e) {
    return {std::nullopt, std::string("bad probe pose: ") + e.what()};
  }
}

// One frame from the driver. A probe without a usable pose has none (stale, reported once until
// it has one again); a failing probe skips the frame (counted, throttled).
void ImagingComponent::tick() {
  hardware::Acquisition a = probe_->acquire();
  if (a.outcome == hardware::Acquisition::Outcome::NotReady) {
    ++stale_frames_;
    if (!reporting_stale_) logger().warn("probe pose unusable: " + a.problem + ": no image until a fresh one");
    reporting_stale_ = true;
    return;
  }
  if (reporting_stale_) logger().info("fresh probe pose: imaging again");
  reporting_stale_ = false;
  if (a.outcome == hardware::Acquisition::Outcome::Failed) {
    logger().throttled(
        runtime::LogLevel::Warn, "probe failed",
        "probe failed, frame skipped: " + a.problem + " (" + std::to_string(++failed_frames_) + " so far)");
    return;
  }
  publish(a.frame);
}

// Image and pose share the acquisition stamp; the pose goes first so that a consumer matching
// contours to poses by stamp normally has the pose already.
void ImagingComponent::publish(const hardware::ProbeFrame& frame) {
  const auto stamp = graph::toTimeMsg(graph::WallClock::time_point(std::chrono::nanoseconds(frame.stamp_ns)));
  const cv::Mat& pixels = frame.image;
  auto image = std::make_shared<sm::Image_>();
  image->header().stamp(stamp);
  image->header().frame_id(graph::frameIdWithSequence(static_cast<std::uint32_t>(frame.sequence)));
  image->height(static_cast<uint32_t>(pixels.rows));
  image->width(static_cast<uint32_t>(pixels.cols));
  image->encoding("mono8");
  image->is_bigendian(0);
  image->step(static_cast<uint32_t>(pixels.cols));
  image->data().resize(static_cast<std::size_t>(pixels.rows) * pixels.cols);
  for (int row = 0; row < pixels.rows; ++row)
    std::memcpy(image->data().data() + static_cast<std::size_t>(row) * pixels.cols, pixels.ptr(row),
                static_cast<std::size_t>(pixels.cols));
  // Imaged at the truth: the frame's pose is what the robot reports at that moment.
  const std::optional<Pose> reported =
      image_at_truth_ ? lookup(latest_pose_, "robot/probe_pose").world_T_probe : frame.world_T_probe;
  if (reported) {
    gm::PoseStamped_ pose;
    pose.header().stamp(stamp);
    pose.header().frame_id("world");
    pose.pose(graph::toPoseMsg(*reported));
    pose_.publish(pose);
  }
  image_.publish(std::shared_ptr<const sm::Image_>(std::move(image)));
  ++frames_published_;
}

}  // namespace sonoservo::perception

SONOSERVO_REGISTER_COMPONENT(sonoservo::perception::ImagingComponent, "imaging")
