#pragma once
// Component `estimation`: contour + probe pose (matched by the acquisition stamp) -> normals.
// normals: model       the phantom's exact surface normals at the contour points (METHOD 7);
//          straight_line | curved_line | quadric | kalman: the model-free estimators (METHOD 9)
//          with the scenario's `estimator:` settings, one per section id: the pipeline's stage
//          (pipeline::SectionNormals) the simulated loop runs too, so the normals belong to the
//          contour's own vertices (the estimator's smoothed resampling with `smooth_points`).
// The probe pose at the contour's acquisition comes from a stamp-keyed cache (pipeline::PoseCache,
// `pose_history` poses, default 500). `pose_source: image` (default): probe/pose, which the imaging
// component stamps like the image (exact match). `pose_source: robot`: the robot's own state
// stream robot/probe_pose (qos::robotState()), interpolated at the contour's stamp between the
// poses around it when they are at most `max_pose_gap` s apart (default 0.02): for a probe whose
// frames carry no pose; a contour waits for the first robot pose after its stamp.
//
// Subscribes segmentation/contour (Contour, qos::stream()), probe/pose (PoseStamped, qos::stream())
//            or robot/probe_pose (PoseStamped, qos::robotState()) with pose_source robot.
// Publishes  estimation/normals (NormalField, qos::stream()): points + normals (probe frame), the
//            contour's stamp, frame_sequence and section_id; `warming_up` while a model-free
//            estimator is in its start-up (METHOD 9.9: provisional normals, the servo keeps to its
//            open loop). Nothing on an estimator fault (counted).
#include <sonoservo/runtime/component.hpp>
#include <sonoservo/runtime/messages.hpp>

#include <atomic>
#include <deque>
#include <memory>
#include <optional>

#include "sonoservo/config/servo_config.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/pipeline/pose_cache.hpp"
#include "sonoservo/pipeline/section_normals.hpp"

namespace sonoservo::config {
struct Scenario;
}

namespace sonoservo::perception {

class EstimationComponent : public runtime::Component {
 public:
  explicit EstimationComponent(const runtime::ComponentOptions& options);
  ~EstimationComponent() override;

  std::uint64_t normalsPublished() const { return published_.load(); }
  std::uint64_t posesReceived() const { return poses_received_.load(); }    ///< usable, into the cache
  std::uint64_t warmingUpFrames() const { return warming_up_.load(); }      ///< published as warming_up
  std::uint64_t faultFrames() const { return faults_.load(); }              ///< estimator faults
  std::uint64_t rejectedContours() const { return rejected_.load(); }       ///< invalid contour, quality 0
  std::uint64_t unmatchedContours() const { return unmatched_.load(); }     ///< no pose with their stamp
  std::string method() const { return config::normalSourceName(source_); }  ///< once configured

 protected:
  void onConfigure() override;

 private:
  using ContourPtr = std::shared_ptr<const sonoservo_msgs::msg::dds_::Contour_>;
  void onContour(const ContourPtr& contour);
  void onPose(const geometry_msgs::msg::dds_::PoseStamped_& pose);
  bool tryProcess(const ContourPtr& contour);
  void process(const sonoservo_msgs::msg::dds_::Contour_& contour, const Pose& world_T_probe);

  estimation::ModelFreeConfig estimatorConfig() const;

  std::string scenario_path_;
  std::string method_;  ///< the `normals` parameter; empty: the scenario's
  config::NormalSource source_ = config::NormalSource::Model;
  int pose_history_;
  bool from_robot_;               ///< pose_source robot: robot/probe_pose interpolated at the contour's stamp
  std::int64_t max_pose_gap_ns_;  ///< robot poses further apart than this are not interpolated
  std::shared_ptr<const config::Scenario> scenario_;
  std::optional<pipeline::PoseCache> poses_;       ///< from onConfigure
  std::deque<ContourPtr> pending_;                 ///< contours whose pose has not arrived yet
  std::optional<pipeline::SectionNormals> stage_;  ///< model-free methods; from onConfigure
  std::atomic<std::uint64_t> poses_received_{0};
  std::atomic<std::uint64_t> published_{0}, warming_up_{0}, faults_{0}, rejected_{0}, unmatched_{0};
  runtime::Publisher<sonoservo_msgs::msg::dds_::NormalField_> normals_;
  runtime::Subscription<geometry_msgs::msg::dds_::PoseStamped_> pose_sub_;
  runtime::Subscription<sonoservo_msgs::msg::dds_::Contour_> contour_sub_;
};

}  // namespace sonoservo::perception
