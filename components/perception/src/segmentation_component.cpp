#include "sonoservo/perception/segmentation_component.hpp"

#include <sonoservo/runtime/component_registry.hpp>

#include "scenario_source.hpp"
#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/config/scenario.hpp"

#include <algorithm>

namespace sonoservo::perception {

namespace bi = builtin_interfaces::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;

namespace {

std::shared_ptr<config::Scenario> optionalScenario(const std::string& component, const std::string& path) {
  return path.empty() ? nullptr : loadScenarioParameter(component, path, config::ScenarioPart::Servo);
}

imaging::ObjectPolarity parsePolarity(const std::string& text) {
  if (text == "dark") return imaging::ObjectPolarity::Dark;
  if (text == "bright") return imaging::ObjectPolarity::Bright;
  return imaging::ObjectPolarity::Auto;
}

}  // namespace

SegmentationComponent::SegmentationComponent(const runtime::ComponentOptions& options)
    : Component(options),
      contour_(context().createPublisher<so::Contour_>("segmentation/contour", runtime::qos::stream())),
      geometry_sub_(context().createSubscription<so::ImageGeometry_>(
          "probe/geometry", runtime::qos::latched(),
          [this](const std::shared_ptr<const so::ImageGeometry_>& g) { onGeometry(*g); })),
      image_sub_(context().createSubscription<sm::Image_>(
          "probe/image", runtime::qos::image(),
          [this](const std::shared_ptr<const sm::Image_>& image) { onImage(*image); })),
      pose_sub_(context().createSubscription<gm::PoseStamped_>(
          "probe/pose", runtime::qos::stream(),
          [this](const std::shared_ptr<const gm::PoseStamped_>& pose) { onPose(*pose); })) {
  auto& p = options.parameters;
  given_.scenario = p.declare<std::string>("scenario", "");
  given_.method = p.declare<std::string>("method", "auto", runtime::check::oneOf({"auto", "binary", "snake"}));
  given_.sections = p.declareOptional<int>("sections", runtime::check::inRange(1, 16));
  given_.points = p.declareOptional<int>("points", runtime::check::inRange(0, 100000));
  if (given_.points && *given_.points > 0 && *given_.points < 3)
    throw runtime::ParameterError("component '" + name() + "': parameter 'points': must be 0 (raw) or >= 3");
  given_.threshold = p.declare<int>("threshold", 128, runtime::check::inRange(1, 254));
  given_.polarity = p.declare<std::string>("polarity", "auto", runtime::check::oneOf({"auto", "dark", "bright"}));
  given_.min_area_px = p.declareOptional<double>("min_area_px", runtime::check::positive<double>());
}

// The scenario (method, sections, points, the snake's start) is read here; given parameters win.
void SegmentationComponent::onConfigure() {
  scenario_ = optionalScenario(name(), given_.scenario);
  pipeline::SegmenterSettings settings;
  try {
    if (scenario_) settings = pipeline::segmenterSettingsFor(*scenario_);
  } catch (const std::exception& e) {
    throw runtime::ParameterError("component '" + name() + "': parameter 'scenario': " + e.what());
  }
  if (given_.method != "auto")
    settings.method = given_.method == "snake" ? config::Segmentation::Snake : config::Segmentation::Threshold;
  const bool snake = settings.method == config::Segmentation::Snake;
  if (snake && !scenario_)
    throw runtime::ParameterError("component '" + name() + "': method 'snake' needs a scenario (where it starts)");
  if (snake && !settings.seed_point && !scenario_->world.hasPhantom())
    throw runtime::ParameterError("component '" + name() + "': the snake needs probe_image.seed_point or a phantom");
  if (given_.sections) settings.sections = *given_.sections;
  if (given_.points) {
    settings.binary.resample_points = *given_.points;
    if (*given_.points >= 3) settings.snake.output_points = *given_.points;
  }
  settings.binary.threshold = given_.threshold;
  settings.binary.polarity = parsePolarity(given_.polarity);
  if (given_.min_area_px) settings.binary.min_area_px = *given_.min_area_px;
  if (snake) settings.sections = 1;  // the snake tracks one section
  settings_ = settings;
  if (segmenter_) {  // configured again: the same geometry with the new settings
    const ImageGeometry g = segmenter_->geometry();
    segmenter_ =
        std::make_unique<pipeline::ImageSegmenter>(g, settings_, scenario_ ? &scenario_->world.phantom : nullptr);
  }
}

void SegmentationComponent::onGeometry(const so::ImageGeometry_& m) {
  ImageGeometry g = graph::fromImageGeometryMsg(m);
  try {
    g.validate();
  } catch (const std::invalid_argument& e) {
    logger().warn(std::string("ignoring a bad probe/geometry: ") + e.what());
    return;
  }
  if (segmenter_ && segmenter_->geometry().width_px == g.width_px && segmenter_->geometry().height_px == g.height_px &&
      segmenter_->geometry().spacing_x == g.spacing_x && segmenter_->geometry().spacing_y == g.spacing_y &&
      segmenter_->geometry().origin == g.origin)
    return;  // the same geometry again (latched re-delivery): keep the snake's track
  segmenter_ =
      std::make_unique<pipeline::ImageSegmenter>(g, settings_, scenario_ ? &scenario_->world.phantom : nullptr);
}

void SegmentationComponent::onPose(const gm::PoseStamped_& msg) {
  if (!segmenter_ || !segmenter_->needsPoseToStart()) return;  // only the snake's start needs a pose
  try {
    poses_.emplace_back(msg.header().stamp(), graph::fromPoseMsg(msg.pose()));
  } catch (const std::invalid_argument&) {
    return;
  }
  while (poses_.size() > 50) poses_.pop_front();
}

void SegmentationComponent::reject(const std::string& why) {
  logger().throttled(runtime::LogLevel::Warn, "image rejected",
                     "image rejected, no contour: " + why + " (" + std::to_string(++rejected_images_) + " so far)");
}

void SegmentationComponent::onImage(const sm::Image_& image) {
  if (!segmenter_) return reject("no probe/geometry received yet");
  if (image.encoding() != "mono8") return reject("encoding '" + image.encoding() + "' (expected mono8)");
  if (image.width() == 0 || image.height() == 0 || image.data().empty()) return reject("empty image");
  if (image.step() < image.width() || image.data().size() != static_cast<std::size_t>(image.step()) * image.height())
    return reject("data size " + std::to_string(image.data().size()) + " does not match step x height");
  // A header over the message's bytes: no copy (OpenCV only reads it).
  const cv::Mat pixels(static_cast<int>(image.height()), static_cast<int>(image.width()), CV_8UC1,
                       const_cast<std::uint8_t*>(image.data().data()), image.step());
  std::optional<Pose> pose;
  if (segmenter_->needsPoseToStart()) {
    const auto found = std::find_if(poses_.rbegin(), poses_.rend(),
                                    [&](const auto& p) { return graph::sameStamp(p.first, image.header().stamp()); });
    if (found != poses_.rend()) pose = found->second;
  }
  std::vector<pipeline::SegmentedContour> found;
  try {
    found = segmenter_->segment(pixels, pose);
  } catch (const imaging::InvalidImage& e) {  // size not the geometry's, ...
    return reject(e.what());
  } catch (const std::exception& e) {
    return reject(std::string("segmentation failed: ") + e.what());
  }
  ++frames_segmented_;
  if (found.empty()) {
    logger().throttled(
        runtime::LogLevel::Warn, "no object",
        segmenter_->lastProblem() + ": no contour" + " (" + std::to_string(++frames_without_object_) + " so far)");
    return;
  }
  if (!segmenter_->needsPoseToStart()) poses_.clear();
  const std::optional<std::uint32_t> sequence = graph::parseFrameSequence(image.header().frame_id());
  const std::uint32_t frame_sequence = sequence ? *sequence : unsequenced_frames_++;
  for (std::size_t i = 0; i < found.size(); ++i) {
    so::Contour_ msg;
    msg.header().stamp(image.header().stamp());
    msg.header().frame_id("probe");
    msg.frame_sequence(frame_sequence);
    msg.section_id(found[i].id);
    msg.points(graph::toPointMsgs(found[i].contour.points));
    msg.quality(found[i].quality);
    contour_.publish(msg);
    ++contours_published_;
  }
}

}  // namespace sonoservo::perception

SONOSERVO_REGISTER_COMPONENT(sonoservo::perception::SegmentationComponent, "segmentation")
