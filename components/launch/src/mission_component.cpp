#include "sonoservo/launch/mission_component.hpp"

#include <atomic>
#include <optional>
#include <iostream>

#include <sonoservo/runtime/component_registry.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/graph/message_conversions.hpp>

#ifdef SONOSERVO_HAVE_GRAPH_CAPTURE
#include <sonoservo/perception/graph_probe.hpp>
#include <sonoservo/pipeline/image_segmenter.hpp>
#endif

namespace sonoservo::launch {
namespace {

namespace msgs = sonoservo_msgs::msg::dds_;
namespace geometry = geometry_msgs::msg::dds_;

double seconds(const builtin_interfaces::msg::dds_::Time_& t) { return t.sec() + t.nanosec() * 1e-9; }

Eigen::VectorXd vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// L of a servo/features message (row-major rows x cols), or empty unless cols is 6 and the
/// sizes agree (the message comes from outside: its sizes are checked, not trusted).
Eigen::MatrixXd interactionOf(const msgs::ServoFeatures_& m) {
  const auto& data = m.interaction_matrix();
  if (m.cols() != 6 || m.rows() == 0 || data.size() != static_cast<std::size_t>(m.rows()) * 6 ||
      m.rows() != m.s().size())
    return {};
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>>(data.data(), m.rows(), 6);
}

config::Scenario loadScenario(const std::string& component, const std::string& path) {
  config::Scenario scenario;
  try {
    scenario = config::loadScenarioFile(path);
  } catch (const std::exception& e) {
    throw runtime::ParameterError("component '" + component + "': parameter 'scenario': " + e.what());
  }
  return scenario;
}

/// `capture: graph`: s* from the image the graph's own probe acquires at the target pose, segmented by
/// the graph's own segmentation (the thesis's desired image; with identical images at the target
/// pose, |s - s*| can reach zero). `capture: scenario`: the scenario's rule, as `sonoservo sim`.
SectionCapture captureFor(const std::string& mode) {
  if (mode == "scenario") return {};
#ifdef SONOSERVO_HAVE_GRAPH_CAPTURE
  return [](const config::Scenario& scenario, const Pose& pose, int index) {
    auto imager = perception::makeGraphImager(scenario);
    pipeline::ImageSegmenter segmenter(imager->geometry(), pipeline::segmenterSettingsFor(scenario),
                                       &scenario.world.phantom);
    const cv::Mat image = imager->image(pose, 1000000u + static_cast<std::uint64_t>(index));
    std::vector<Contour> sections;
    for (auto& s : segmenter.segment(image, pose)) sections.push_back(std::move(s.contour));
    if (sections.empty())
      throw std::runtime_error("no section segmented at the target pose: " + segmenter.lastProblem());
    return sections;
  };
#else
  throw runtime::ParameterError("mission: parameter 'capture': 'graph' needs the perception components in the build");
#endif
}

std::string defaultCapture() {
#ifdef SONOSERVO_HAVE_GRAPH_CAPTURE
  return "graph";
#else
  return "scenario";
#endif
}

}  // namespace

struct MissionComponent::Impl {
  mutable std::mutex mutex;
  std::string scenario_path, capture;
  std::optional<MissionRecorder> recorder;  ///< from onConfigure: the scenario and its captured targets
  MissionAction outcome = MissionAction::None;
  int sent = -1;
  std::string last_status = "no servo status yet";
  std::atomic<std::uint64_t> bad_poses{0};
  runtime::Publisher<msgs::ServoTarget_> target;
  runtime::Publisher<msgs::Contour_> desired;  ///< the target's captured sections (live views draw them)
  runtime::Subscription<msgs::ServoStatus_> status;
  runtime::Subscription<msgs::ServoFeatures_> features;
  runtime::Subscription<geometry::TwistStamped_> commands;
  runtime::Subscription<geometry::PoseStamped_> poses;
  runtime::Subscription<geometry::WrenchStamped_> wrenches;
  runtime::Subscription<msgs::ForceStatus_> force_status;
  runtime::TimerHandle timer;
  bool in_contact = false;  ///< under force control: the robot's force loop has tracked (approach over)

  /// Under force control the servo starts in contact: no target before the approach is over.
  bool readyForTargets() const { return !recorder->scenario().servo.force || in_contact; }

  void onForceStatus(const msgs::ForceStatus_& m) {  // with the mutex held
    namespace c = sonoservo_msgs::msg::ForceStatus_Constants;
    if (!recorder || !recorder->scenario().servo.force) return;
    if (m.phase() == c::PHASE_TRACK && !in_contact) {
      in_contact = true;
      recorder->onTracking(seconds(m.header().stamp()));
      sendCurrentTarget();
    }
    // The force loop retracts or rests with a reason: the servo cannot go on (the robot is at rest).
    if ((m.phase() == c::PHASE_RETRACT || m.phase() == c::PHASE_REST) && !m.fault().empty() &&
        outcome == MissionAction::None) {
      recorder->abort("force loop: " + m.fault());
      outcome = MissionAction::Failed;
    }
  }

  void sendCurrentTarget() {  // with the mutex held
    if (!recorder || !readyForTargets()) return;
    const int index = recorder->currentTarget();
    if (index < 0 || index == sent) return;
    msgs::ServoTarget_ t;
    t.header().stamp().sec(static_cast<std::int32_t>(std::time(nullptr)));
    t.header().frame_id("world");
    t.target_id(static_cast<std::uint32_t>(index));
    std::string names;
    for (const auto& n : recorder->scenario().servo.feature_names) names += (names.empty() ? "" : ",") + n;
    t.feature_set(names);
    const auto& s_star = recorder->target(index).s_star;
    t.s_star(std::vector<double>(s_star.data(), s_star.data() + s_star.size()));
    t.has_pose(true);  // informational: the servo uses s_star when it is given
    t.pose(graph::toPoseMsg(recorder->scenario().targets[index].pose));
    t.tolerance(recorder->scenario().servo.control.tolerance);
    if (!target.publish(t)) return;
    sent = index;
    const auto& sections = recorder->target(index).sections;
    for (std::size_t k = 0; k < sections.size(); ++k) {
      msgs::Contour_ c;
      c.header(t.header());
      c.header().frame_id("probe");
      c.section_id(static_cast<std::uint32_t>(k));
      c.points(graph::toPointMsgs(sections[k].points));
      c.quality(1.0);
      desired.publish(c);
    }
  }
};

MissionComponent::MissionComponent(const runtime::ComponentOptions& options)
    : Component(options), impl_(std::make_unique<Impl>()) {
  impl_->scenario_path = options.parameters.declare<std::string>("scenario", "", runtime::check::notEmpty());
  impl_->capture = options.parameters.declare<std::string>("capture", defaultCapture(),
                                                           runtime::check::oneOf({"graph", "scenario"}));
  auto& ctx = context();
  Impl* impl = impl_.get();
  impl->target = ctx.createPublisher<msgs::ServoTarget_>("servo/target", runtime::qos::latched());
  runtime::QosProfile desired = runtime::qos::latched();
  desired.depth = 4;  // one sample per section of the target (two-section targets, METHOD 10.3)
  impl->desired = ctx.createPublisher<msgs::Contour_>("servo/desired_contour", desired);
  impl->status = ctx.createSubscription<msgs::ServoStatus_>(
      "servo/status", runtime::qos::latched(), [impl](const std::shared_ptr<const msgs::ServoStatus_>& m) {
        std::lock_guard lock(impl->mutex);
        StatusSample s;
        s.state = static_cast<pipeline::ServoState>(m->state());
        s.target_id = static_cast<int>(m->target_id());
        s.iteration = static_cast<int>(m->iteration());
        s.error_norm = m->error_norm();
        s.reason = m->fault_reason();
        impl->last_status = std::string(pipeline::toString(s.state)) + " target " + std::to_string(s.target_id) +
                            (s.reason.empty() ? "" : " (" + s.reason + ")");
        if (!impl->recorder) return;
        const MissionAction action = impl->recorder->onStatus(s);
        if (action == MissionAction::SendTarget) impl->sendCurrentTarget();
        if (action == MissionAction::Done || action == MissionAction::Failed) impl->outcome = action;
      });
  impl->features = ctx.createSubscription<msgs::ServoFeatures_>(
      "servo/features", runtime::qos::stream(), [impl](const std::shared_ptr<const msgs::ServoFeatures_>& m) {
        std::lock_guard lock(impl->mutex);
        if (!impl->recorder) return;
        impl->recorder->onFeatures(FeatureSample{seconds(m->header().stamp()), static_cast<int>(m->target_id()),
                                                 vector(m->s()), vector(m->s_star()), vector(m->error()),
                                                 interactionOf(*m)});
      });
  impl->commands = ctx.createSubscription<geometry::TwistStamped_>(
      "servo/cmd_twist", runtime::qos::stream(), [impl](const std::shared_ptr<const geometry::TwistStamped_>& m) {
        const Twist v = graph::fromTwistMsg(m->twist());
        std::lock_guard lock(impl->mutex);
        if (impl->recorder) impl->recorder->onCommand(CommandSample{seconds(m->header().stamp()), v});
      });
  impl->poses = ctx.createSubscription<geometry::PoseStamped_>(
      "robot/probe_pose", runtime::qos::robotState(),
      [impl, log = &ctx.logger()](const std::shared_ptr<const geometry::PoseStamped_>& m) {
        Pose pose;
        try {
          pose = graph::fromPoseMsg(m->pose());
        } catch (const std::invalid_argument& e) {  // not recorded: the trace keeps the last good pose
          log->throttled(runtime::LogLevel::Warn, "bad pose",
                         std::string("ignoring a bad robot/probe_pose: ") + e.what() + " (" +
                             std::to_string(impl->bad_poses.fetch_add(1) + 1) + " so far)");
          return;
        }
        std::lock_guard lock(impl->mutex);
        if (impl->recorder) impl->recorder->onPose(PoseSample{seconds(m->header().stamp()), pose});
      });
  impl->wrenches = ctx.createSubscription<geometry::WrenchStamped_>(
      "robot/wrench", runtime::qos::robotState(), [impl](const std::shared_ptr<const geometry::WrenchStamped_>& m) {
        const Vector6d w = graph::fromWrenchMsg(m->wrench());
        if (!w.allFinite()) return;  // a saturated or broken sensor: the robot's force loop reacts, not the trace
        std::lock_guard lock(impl->mutex);
        if (impl->recorder) impl->recorder->onWrench(WrenchSample{seconds(m->header().stamp()), w});
      });
  impl->force_status = ctx.createSubscription<msgs::ForceStatus_>(
      "robot/force_status", runtime::qos::robotState(), [impl](const std::shared_ptr<const msgs::ForceStatus_>& m) {
        std::lock_guard lock(impl->mutex);
        impl->onForceStatus(*m);
      });
  // The first target once active (publishers open after onActivate); latched, so a servo that
  // starts later still gets it.
  impl->timer = ctx.createTimer(std::chrono::milliseconds(50), [impl] {
    std::lock_guard lock(impl->mutex);
    if (impl->sent < 0) impl->sendCurrentTarget();
  });
}

MissionComponent::~MissionComponent() = default;

// The scenario is read and every target's s* captured here, not at construction (a capture from
// images renders and segments one frame per target).
void MissionComponent::onConfigure() {
  config::Scenario scenario = loadScenario(name(), impl_->scenario_path);
  std::optional<MissionRecorder> recorder;
  try {
    recorder.emplace(std::move(scenario), captureFor(impl_->capture));
  } catch (const runtime::ParameterError&) {
    throw;
  } catch (const std::exception& e) {
    throw runtime::ParameterError("component '" + name() + "': cannot capture the targets: " + e.what());
  }
  std::lock_guard lock(impl_->mutex);
  impl_->recorder = std::move(recorder);
  impl_->sent = -1;
  impl_->outcome = MissionAction::None;
  impl_->in_contact = false;
}

void MissionComponent::onCleanup() {
  std::lock_guard lock(impl_->mutex);
  impl_->recorder.reset();
}

MissionAction MissionComponent::outcome() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->outcome;
}
void MissionComponent::abort(const std::string& reason) {
  std::lock_guard lock(impl_->mutex);
  if (impl_->recorder) impl_->recorder->abort(reason);
  if (impl_->outcome == MissionAction::None) impl_->outcome = MissionAction::Failed;
}
results::RunResult MissionComponent::result() const {
  std::lock_guard lock(impl_->mutex);
  if (!impl_->recorder) throw std::logic_error("mission '" + name() + "': no result before configure");
  return impl_->recorder->result();
}
bool MissionComponent::robotAtRest(double window) const {
  std::lock_guard lock(impl_->mutex);
  return impl_->recorder && impl_->recorder->atRest(window, 1e-6, 1e-5);
}
std::string MissionComponent::lastStatus() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->last_status;
}

}  // namespace sonoservo::launch

SONOSERVO_REGISTER_COMPONENT(sonoservo::launch::MissionComponent, "mission")
