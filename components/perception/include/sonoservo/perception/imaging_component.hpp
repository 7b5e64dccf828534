#pragma once
// Component `imaging`: runs a hardware::ProbeDriver at `rate` and publishes each frame it gives.
// The driver is the simulated probe of the scenario (hardware/simulated: the scenario's imager
// fed with the latest robot/probe_pose sample); when no pose is newer than `pose_timeout` the
// driver has no frame (counted as stale). A frame that knows its pose publishes it on probe/pose.
// A scenario with a hand-eye error (hand_eye: error) images where the probe really is, the
// simulator's sim/probe_pose, and publishes on probe/pose what the robot reports (robot/probe_pose):
// the rest of the graph sees the robot's belief, as with a real robot and scanner.
//
// Publishes  probe/image (sensor_msgs Image mono8, qos::image(); header.stamp = acquisition time,
//            header.frame_id = "probe#<frame sequence>"), probe/pose (PoseStamped, world frame,
//            qos::stream(), the image's exact stamp), probe/geometry (ImageGeometry, qos::latched()).
// Subscribes robot/probe_pose and sim/probe_pose (PoseStamped, qos::robotState()).
#include <sonoservo/runtime/component.hpp>
#include <sonoservo/runtime/messages.hpp>

#include <atomic>
#include <memory>
#include <optional>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::hardware {
class ProbeDriver;
struct ProbeFrame;
}  // namespace sonoservo::hardware
namespace sonoservo::hardware::simulated {
struct PoseLookup;
}
namespace sonoservo::config {
struct Scenario;
}

namespace sonoservo::perception {

class ImagingComponent : public runtime::Component {
 public:
  explicit ImagingComponent(const runtime::ComponentOptions& options);
  ~ImagingComponent() override;

  std::uint64_t framesPublished() const { return frames_published_.load(); }
  std::uint64_t staleFrames() const { return stale_frames_.load(); }    ///< ticks skipped: no fresh pose
  std::uint64_t failedFrames() const { return failed_frames_.load(); }  ///< probe errors
  std::string probeName() const;                                        ///< "binary", "bmode", "volume" once configured

 protected:
  void onConfigure() override;
  void onActivate() override;
  void onDeactivate() override;
  void onCleanup() override;

 private:
  void onProbePose(const geometry_msgs::msg::dds_::PoseStamped_& pose);
  void tick();
  void publish(const hardware::ProbeFrame& frame);
  void publishGeometry();
  hardware::simulated::PoseLookup latestPose() const;  ///< the simulated probe's pose source
  hardware::simulated::PoseLookup lookup(const std::optional<geometry_msgs::msg::dds_::PoseStamped_>& sample,
                                         const char* topic) const;

  std::string scenario_path_;
  double rate_;
  double pose_timeout_;
  double max_future_stamp_;  // s: a pose stamped further ahead of this clock is refused
  std::shared_ptr<const config::Scenario> scenario_;
  std::unique_ptr<hardware::ProbeDriver> probe_;
  std::optional<geometry_msgs::msg::dds_::PoseStamped_> latest_pose_;
  std::optional<geometry_msgs::msg::dds_::PoseStamped_> latest_true_pose_;
  bool image_at_truth_ = false;  ///< the scenario has a hand-eye error: image at sim/probe_pose
  bool reporting_stale_ = false;
  bool frame_queued_ = false;  ///< a frame task is waiting on the executor
  std::atomic<std::uint64_t> frames_published_{0}, stale_frames_{0}, failed_frames_{0};
  runtime::TimerHandle timer_;
  runtime::Publisher<sensor_msgs::msg::dds_::Image_> image_;
  runtime::Publisher<geometry_msgs::msg::dds_::PoseStamped_> pose_;
  runtime::Publisher<sonoservo_msgs::msg::dds_::ImageGeometry_> geometry_;
  runtime::Subscription<geometry_msgs::msg::dds_::PoseStamped_> probe_pose_;
  runtime::Subscription<geometry_msgs::msg::dds_::PoseStamped_> true_pose_;
};

}  // namespace sonoservo::perception
