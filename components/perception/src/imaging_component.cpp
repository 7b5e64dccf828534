#include "sonoservo/perception/imaging_component.hpp"

#include <sonoservo/runtime/component_registry.hpp>

#include <cmath>
#include <cstring>

#include "scenario_source.hpp"
#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/hardware/probe_driver.hpp"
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
          [this](const std::shared_ptr<const gm::PoseStamped_>& pose) { onProbePose(*pose); })) {}

ImagingComponent::~ImagingComponent() = default;

std::string ImagingComponent::probeName() const { return probe_ ? probe_->name() : "none"; }

void ImagingComponent::onConfigure() {
  scenario_ = loadScenarioParameter(name(), scenario_path_);  // kept: the probe points to its phantom
  try {
    probe_ = makeGraphProbe(*scenario_);
  } catch (const std::exception& e) {
    throw runtime::ParameterError("component '" + name() + "': parameter 'scenario': " + e.what());
  }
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
  timer_ = context().createTimer(std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / rate_)), [this] {
    if (frame_queued_) return;
    frame_queued_ = true;
    context().executor().post([this] {
      frame_queued_ = false;
      if (isActive()) tick();
    });
  });
}

void ImagingComponent::onDeactivate() { timer_.cancel(); }

void ImagingComponent::onProbePose(const gm::PoseStamped_& pose) { latest_pose_ = pose; }

// One frame: image and pose share the acquisition stamp; the pose goes first so that a consumer
// matching contours to poses by stamp normally has the pose already.
void ImagingComponent::tick() {
  const auto problem = latest_pose_ ? graph::stampProblem(latest_pose_->header().stamp(), pose_timeout_, max_future_stamp_)
                                    : std::optional<std::string>("no probe pose yet on robot/probe_pose");
  if (problem) {
    ++stale_frames_;
    if (!reporting_stale_) logger().warn("probe pose unusable: " + *problem + ": no image until a fresh one");
    reporting_stale_ = true;
    return;
  }
  if (reporting_stale_) logger().info("fresh probe pose: imaging again");
  reporting_stale_ = false;
  Pose world_T_probe;
  try {
    world_T_probe = graph::fromPoseMsg(latest_pose_->pose());
  } catch (const std::invalid_argument& e) {
    logger().throttled(runtime::LogLevel::Warn, "bad probe pose",
                      std::string("bad probe pose, frame skipped: ") + e.what() + " (" + std::to_string(++failed_frames_) + " so far)");
    return;
  }
  const auto stamp = graph::nowMsg();
  const std::uint32_t sequence = next_sequence_++;
  cv::Mat pixels;
  try {
    pixels = probe_->acquire(world_T_probe, sequence);
  } catch (const std::exception& e) {
    logger().throttled(runtime::LogLevel::Warn, "probe failed",
                      std::string("probe failed, frame skipped: ") + e.what() + " (" + std::to_string(++failed_frames_) + " so far)");
    return;
  }
  auto image = std::make_shared<sm::Image_>();
  image->header().stamp(stamp);
  image->header().frame_id(graph::frameIdWithSequence(sequence));
  image->height(static_cast<uint32_t>(pixels.rows));
  image->width(static_cast<uint32_t>(pixels.cols));
  image->encoding("mono8");
  image->is_bigendian(0);
  image->step(static_cast<uint32_t>(pixels.cols));
  image->data().resize(static_cast<std::size_t>(pixels.rows) * pixels.cols);
  for (int row = 0; row < pixels.rows; ++row)
    std::memcpy(image->data().data() + static_cast<std::size_t>(row) * pixels.cols, pixels.ptr(row),
                static_cast<std::size_t>(pixels.cols));

  gm::PoseStamped_ pose;
  pose.header().stamp(stamp);
  pose.header().frame_id("world");
  pose.pose(latest_pose_->pose());
  pose_.publish(pose);
  image_.publish(std::shared_ptr<const sm::Image_>(std::move(image)));
  ++frames_published_;
}

}  // namespace sonoservo::perception

SONOSERVO_REGISTER_COMPONENT(sonoservo::perception::ImagingComponent, "imaging")
