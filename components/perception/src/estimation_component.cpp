#include "sonoservo/perception/estimation_component.hpp"

#include <sonoservo/runtime/component_registry.hpp>

#include "scenario_source.hpp"
#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::perception {

namespace gm = geometry_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;

namespace {
constexpr std::size_t kMaxPendingContours = 16;
// One estimator per section id, and ids come from outside: bounded like segmentation's `sections`
// (1..16), so a stream of made-up ids cannot grow the estimator map without end.
constexpr std::uint32_t kMaxSectionId = 15;
}  // namespace

EstimationComponent::EstimationComponent(const runtime::ComponentOptions& options)
    : Component(options),
      scenario_path_(options.parameters.declare<std::string>("scenario", "", runtime::check::notEmpty())),
      method_(options.parameters.declare<std::string>(
          "normals", "",
          [](const std::string& v) -> std::optional<std::string> {
            if (v.empty() || config::normalSourceFromName(v)) return std::nullopt;
            return "must be one of model, straight_line, curved_line, quadric, kalman (empty: the scenario's)";
          })),
      pose_history_(options.parameters.declare<int>("pose_history", 500, runtime::check::inRange(1, 100000))),
      from_robot_(options.parameters.declare<std::string>("pose_source", "image",
                                                          runtime::check::oneOf({"image", "robot"})) == "robot"),
      max_pose_gap_ns_(static_cast<std::int64_t>(
          1e9 * options.parameters.declare<double>("max_pose_gap", 0.02, runtime::check::inRange(1e-6, 1.0)))),
      normals_(context().createPublisher<so::NormalField_>("estimation/normals", runtime::qos::stream())),
      pose_sub_(context().createSubscription<gm::PoseStamped_>(
          from_robot_ ? "robot/probe_pose" : "probe/pose",
          from_robot_ ? runtime::qos::robotState() : runtime::qos::stream(),
          [this](const std::shared_ptr<const gm::PoseStamped_>& pose) { onPose(*pose); })),
      contour_sub_(context().createSubscription<so::Contour_>("segmentation/contour", runtime::qos::stream(),
                                                              [this](const ContourPtr& c) { onContour(c); })) {}

EstimationComponent::~EstimationComponent() = default;

// The scenario's estimator settings for its own method; the thesis tuning of another method the
// `normals` parameter asks for (the scenario's `estimator:` keys were read for its own method).
estimation::ModelFreeConfig EstimationComponent::estimatorConfig() const {
  if (source_ == scenario_->servo.normals) return scenario_->servo.estimator.value();
  estimation::ModelFreeConfig c = estimation::ModelFreeConfig::defaultsFor(config::estimationMethod(source_));
  c.resampling.point_count = scenario_->servo.contour_points;
  return c;
}

void EstimationComponent::onConfigure() {
  scenario_ = loadScenarioParameter(name(), scenario_path_, config::ScenarioPart::Servo);
  source_ = method_.empty() ? scenario_->servo.normals : config::normalSourceFromName(method_).value();
  if (source_ == config::NormalSource::Model && !scenario_->world.hasPhantom())
    throw runtime::ParameterError("component '" + name() + "': normals 'model' needs the scenario's phantom");
  stage_.reset();
  if (source_ != config::NormalSource::Model) stage_.emplace(estimatorConfig(), static_cast<int>(kMaxSectionId) + 1);
  poses_.emplace(static_cast<std::size_t>(pose_history_));
  pending_.clear();
  logger().info("normals: " + method());
}

void EstimationComponent::onPose(const gm::PoseStamped_& msg) {
  if (!poses_) return;  // not configured
  try {
    poses_->add(graph::stampNanoseconds(msg.header().stamp()), graph::fromPoseMsg(msg.pose()));
  } catch (const std::invalid_argument& e) {
    logger().warn(std::string("ignoring a bad probe/pose: ") + e.what());
    return;
  }
  ++poses_received_;
  for (auto it = pending_.begin(); it != pending_.end();) it = tryProcess(*it) ? pending_.erase(it) : std::next(it);
}

void EstimationComponent::onContour(const ContourPtr& contour) {
  if (!poses_) return;  // not configured
  if (tryProcess(contour)) return;
  pending_.push_back(contour);
  if (pending_.size() > kMaxPendingContours) {
    pending_.pop_front();
    logger().throttled(runtime::LogLevel::Warn, "contour dropped",
                       std::string("contour dropped: no probe/pose with its stamp arrived (") +
                           std::to_string(++unmatched_) + " so far)");
  }
}

// pose_source image: the pose with exactly the contour's stamp (the imaging component stamps both
// alike). robot: the robot's poses around the contour's acquisition stamp, interpolated (a device
// whose frames carry no pose); the contour waits for the first robot pose after its stamp.
bool EstimationComponent::tryProcess(const ContourPtr& contour) {
  const std::int64_t stamp = graph::stampNanoseconds(contour->header().stamp());
  const auto pose = from_robot_ ? poses_->interpolated(stamp, max_pose_gap_ns_) : poses_->exact(stamp);
  if (!pose) return false;
  process(*contour, *pose);
  return true;
}

void EstimationComponent::process(const so::Contour_& msg, const Pose& world_T_probe) {
  if (msg.section_id() > kMaxSectionId) {
    logger().throttled(runtime::LogLevel::Warn, "contour rejected",
                       "contour rejected: section_id " + std::to_string(msg.section_id()) + " > " +
                           std::to_string(kMaxSectionId) + " (" + std::to_string(++rejected_) + " so far)");
    return;
  }
  Contour contour;
  contour.points = graph::fromPointMsgs(msg.points());
  try {
    if (!(msg.quality() > 0)) throw InvalidContour("quality 0 (segmentation error)");
    validateContour(contour);
    contour = counterClockwise(std::move(contour));
  } catch (const InvalidContour& e) {
    logger().throttled(
        runtime::LogLevel::Warn, "contour rejected",
        std::string("contour rejected, no normals: ") + e.what() + " (" + std::to_string(++rejected_) + " so far)");
    return;
  }
  so::NormalField_ field;
  field.header().stamp(msg.header().stamp());
  field.header().frame_id("probe");
  field.frame_sequence(msg.frame_sequence());
  field.section_id(msg.section_id());
  if (source_ == config::NormalSource::Model) {
    field.points(graph::toPointMsgs(contour.points));
    field.normals(graph::toVectorMsgs(phantom::normalsAt(scenario_->world.phantom, world_T_probe, contour.points)));
  } else {
    const pipeline::SectionEstimate e = stage_->update(msg.section_id(), contour, world_T_probe);
    if (!e.hasNormals()) {
      logger().throttled(
          runtime::LogLevel::Warn, "normal estimation fault",
          "normal estimation fault, no normals: " + e.reason + " (" + std::to_string(++faults_) + " so far)");
      return;
    }
    if (e.warmingUp()) ++warming_up_;
    field.warming_up(e.warmingUp());
    field.points(graph::toPointMsgs(e.contour.points));
    field.normals(graph::toVectorMsgs(e.contour.normals));
  }
  normals_.publish(field);
  ++published_;
}

}  // namespace sonoservo::perception

SONOSERVO_REGISTER_COMPONENT(sonoservo::perception::EstimationComponent, "estimation")
