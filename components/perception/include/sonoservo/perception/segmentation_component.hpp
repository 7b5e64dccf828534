#pragma once
// Component `segmentation`: image + geometry -> section contours (probe frame, metres,
// counter-clockwise). method binary: OpenCV contour extraction with sub-pixel refinement at the
// threshold crossing (imaging binary_segmentation), resampled to `points` vertices. method
// snake (B-mode images): the polar snake of imaging, started once from the scenario's
// probe_image.seed_point or from the exact section at the first image's pose (the user's click in
// the thesis's interface, as `sonoservo sim` does), then tracking frame to frame.
//
// Subscribes probe/image (qos::image()), probe/geometry (qos::latched()), and for the snake's
//            start probe/pose (qos::stream()).
// Publishes  segmentation/contour (Contour, qos::stream()): one message per section found, at most
//            `sections`, section_id 0 = largest; header.stamp = the image's stamp, frame_sequence
//            = the image's sequence ("probe#<seq>" frame id).
// A bad image (wrong encoding, size not the geometry's, empty, inconsistent step), a missing
// geometry or an image without any object gives no contour: a log line and a counter.
#include <sonoservo/runtime/component.hpp>
#include <sonoservo/runtime/messages.hpp>

#include <atomic>
#include <deque>
#include <memory>
#include <optional>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/pipeline/image_segmenter.hpp"

namespace sonoservo::config {
struct Scenario;
}

namespace sonoservo::perception {

class SegmentationComponent : public runtime::Component {
 public:
  explicit SegmentationComponent(const runtime::ComponentOptions& options);

  std::uint64_t contoursPublished() const { return contours_published_.load(); }
  std::uint64_t framesSegmented() const { return frames_segmented_.load(); }
  std::uint64_t rejectedImages() const { return rejected_images_.load(); }  ///< bad encoding/size/empty, no geometry
  std::uint64_t framesWithoutObject() const { return frames_without_object_.load(); }  ///< or snake lost
  /// "binary" or "snake", once configured
  std::string method() const { return config::segmentationName(settings_.method); }

 protected:
  void onConfigure() override;

 private:
  /// The parameters as given; the scenario's settings fill the rest in onConfigure.
  struct Given {
    std::string scenario, method, polarity;
    std::optional<int> sections, points;
    int threshold = 128;
    std::optional<double> min_area_px;
  };
  void onGeometry(const sonoservo_msgs::msg::dds_::ImageGeometry_& geometry);
  void onImage(const sensor_msgs::msg::dds_::Image_& image);
  void onPose(const geometry_msgs::msg::dds_::PoseStamped_& pose);
  void reject(const std::string& why);

  Given given_;
  pipeline::SegmenterSettings settings_;
  std::shared_ptr<const config::Scenario> scenario_;                         ///< snake: the phantom it starts from
  std::unique_ptr<pipeline::ImageSegmenter> segmenter_;                      ///< made when the geometry arrives
  std::deque<std::pair<builtin_interfaces::msg::dds_::Time_, Pose>> poses_;  ///< until the snake starts
  std::uint32_t unsequenced_frames_ = 0;
  std::atomic<std::uint64_t> contours_published_{0}, frames_segmented_{0}, rejected_images_{0},
      frames_without_object_{0};
  runtime::Publisher<sonoservo_msgs::msg::dds_::Contour_> contour_;
  runtime::Subscription<sonoservo_msgs::msg::dds_::ImageGeometry_> geometry_sub_;
  runtime::Subscription<sensor_msgs::msg::dds_::Image_> image_sub_;
  runtime::Subscription<geometry_msgs::msg::dds_::PoseStamped_> pose_sub_;
};

}  // namespace sonoservo::perception
