// The `servo` component: on each frame's normal field, features, interaction matrix and control law
// (ServoStateMachine, DDS-free) and the frame-rate command on servo/cmd_twist for the streamer.
//
// Parameters: scenario (path, required): features, sections, gain, tolerance, excitation and holds;
// max_frame_age (s, default 0.5): an older frame is stale (zero command, fault); max_future_stamp (s,
// default 0.05): a frame stamped further ahead of this clock is refused the same way; frame_timeout
// (s, default 5 control periods): no frame at all for longer gives a zero command and a fault, and
// abandon_after_silence (s, default 5) abandons the target (a stage that restarts within it resumes).
// Topics: in estimation/normals (NormalField, points + normals; `warming_up` frames extend the open
// loop and never reach a target), servo/target (latched);
// out servo/cmd_twist (TwistStamped, stamp = the frame's acquisition stamp), servo/features,
// servo/status (latched, on change).
#include <sonoservo/runtime/component_registry.hpp>

#include <iostream>
#include <map>
#include <optional>

#include "message_conversion.hpp"
#include "sonoservo/pipeline/settings_from_config.hpp"
#include "sonoservo/pipeline/frame_assembler.hpp"
#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/pipeline/target_capture.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::control {
namespace {

using pipeline::kAbandonedPrefix;
using pipeline::ServoFrame;
using pipeline::ServoState;
using pipeline::ServoStateMachine;
using pipeline::ServoStep;
using pipeline::ServoTargetSpec;

using runtime::ComponentOptions;
using NormalField = msgs::NormalField_;

config::Scenario loadScenario(const std::string& component, const std::string& path) {
  config::Scenario scenario;
  try {
    scenario = config::loadScenarioFile(path, config::ScenarioPart::Servo);  // no world needed beside real devices
  } catch (const std::exception& e) {
    throw runtime::ParameterError("component '" + component + "': parameter 'scenario': " + e.what());
  }
  // The feed-forward needs the probe's measured twist; the graph's frames do not carry it yet, and
  // the commanded one differs from it (acceleration limits, the force loop): refused, not guessed.
  if (scenario.servo.compensation.type != MotionCompensationParameters::Type::None)
    throw runtime::ParameterError("component '" + component +
                                  "': parameter 'scenario': compensation: runs in `sonoservo sim` only for now "
                                  "(the graph's frames carry no measured probe twist)");
  return scenario;
}

class Servo : public runtime::Component {
 public:
  explicit Servo(const ComponentOptions& options)
      : Component(options),
        scenario_path_(options.parameters.declare<std::string>("scenario", "", runtime::check::notEmpty())),
        max_frame_age_(options.parameters.declare<double>("max_frame_age", 0.5, runtime::check::positive<double>())),
        max_future_stamp_(options.parameters.declare<double>("max_future_stamp", graph::kDefaultMaxFutureStamp,
                                                             runtime::check::positive<double>())),
        given_frame_timeout_(
            options.parameters.declareOptional<double>("frame_timeout", runtime::check::positive<double>())),
        abandon_after_silence_(
            options.parameters.declare<double>("abandon_after_silence", 5.0, runtime::check::positive<double>())),
        command_(context().createPublisher<geometry::TwistStamped_>("servo/cmd_twist", runtime::qos::stream())),
        features_(context().createPublisher<msgs::ServoFeatures_>("servo/features", runtime::qos::stream())),
        status_(context().createPublisher<msgs::ServoStatus_>("servo/status", runtime::qos::latched())),
        target_(context().createSubscription<msgs::ServoTarget_>(
            "servo/target", runtime::qos::latched(),
            [this](const std::shared_ptr<const msgs::ServoTarget_>& t) { onTarget(*t); })),
        normals_(context().createSubscription<NormalField>(
            "estimation/normals", runtime::qos::stream(),
            [this](const std::shared_ptr<const NormalField>& f) { onNormals(*f); })) {
    // The first status (IDLE) once active: publishers open only after onActivate().
    announce_ = context().createTimer(std::chrono::milliseconds(200), [this] {
      if (!published_) publishStatus(ServoStep{});
    });
    watchdog_ = context().createTimer(std::chrono::milliseconds(10), [this] { checkSilence(); });
  }

 protected:
  // The scenario (features, sections, gains, excitation, holds) is read here, not at construction.
  void onConfigure() override {
    scenario_ = loadScenario(name(), scenario_path_);
    frame_timeout_ = given_frame_timeout_.value_or(5.0 * scenario_.servo.control.period);
    machine_.emplace(pipeline::servoSettings(scenario_));
    assembler_.emplace(machine_->settings().features.sections());
    labels_ = machine_->settings().features.labels();
  }
  void onCleanup() override {
    machine_.reset();
    assembler_.reset();
  }
  void onActivate() override {
    published_ = false;
    last_frame_ = Clock::now();
  }
  void onDeactivate() override {
    // The streamer ramps to zero on its own when commands stop; say it explicitly anyway.
    geometry::TwistStamped_ zero;
    zero.header().stamp(graph::nowMsg());
    command_.publish(zero);  // gated: dropped once inactive, harmless
  }

 private:
  void onTarget(const msgs::ServoTarget_& t) {
    ServoTargetSpec spec;
    spec.id = static_cast<int>(t.target_id());
    if (t.tolerance() > 0) spec.tolerance = t.tolerance();
    try {
      if (!t.s_star().empty()) {
        spec.s_star =
            Eigen::Map<const Eigen::VectorXd>(t.s_star().data(), static_cast<Eigen::Index>(t.s_star().size()));
      } else if (t.has_pose()) {
        // s* from a pose: the exact section of the scenario's phantom there (as the simulated loop).
        if (!scenario_.world.hasPhantom())
          throw std::invalid_argument("target " + std::to_string(spec.id) +
                                      " is a pose, which needs the scenario's phantom (give s_star)");
        pipeline::CapturedTarget captured =
            pipeline::captureTarget(scenario_.world.phantom, graph::fromPoseMsg(t.pose()),
                                    machine_->settings().features, scenario_.servo.contour_points);
        spec.s_star = captured.s_star;
        spec.desired_sections = std::move(captured.sections);  // L(s*) for control.interaction
      } else {
        throw std::invalid_argument("target " + std::to_string(spec.id) + " has neither s_star nor a pose");
      }
      machine_->setTarget(spec);
    } catch (const std::exception& e) {
      logger().warn(std::string("rejected target: ") + e.what());
      ServoStep rejected;
      rejected.state = ServoState::Fault;
      rejected.target_id = spec.id;
      rejected.reason = std::string("rejected target: ") + e.what();
      publishStatus(rejected);
      return;
    }
    ServoStep step;
    step.state = machine_->state();
    step.target_id = spec.id;
    publishStatus(step);
  }

  // A frame that never comes is a fault too: the streamer would hold the last command for its
  // timeout, so the servo says zero and why as soon as the frames stop (10 ms resolution).
  void checkSilence() {
    const double silent = std::chrono::duration<double>(Clock::now() - last_frame_).count();
    if (!machine_->targetInProgress() || silent <= frame_timeout_) {
      silence_reported_ = false;
      return;
    }
    const ServoStep step = machine_->onSilence(silent, frame_timeout_, abandon_after_silence_);
    if (!silence_reported_ || step.reason.starts_with(kAbandonedPrefix)) {
      geometry::TwistStamped_ zero;  // once at the onset: the streamer holds it and ramps to rest
      zero.header().stamp(graph::nowMsg());
      zero.header().frame_id("probe");
      command_.publish(zero);
    }
    silence_reported_ = true;
    publishStatus(step);
  }

  void onNormals(const NormalField& field) {
    last_frame_ = Clock::now();
    if (const auto problem = graph::stampProblem(field.header().stamp(), max_frame_age_, max_future_stamp_)) {
      publish(machine_->onBadFrame("frame " + std::to_string(field.frame_sequence()) + ": " + *problem),
              field.frame_sequence(), field.header().stamp());
      return;
    }
    if (static_cast<int>(field.section_id()) >= machine_->settings().features.sections()) return;  // not servoed on
    Contour section;
    try {
      section = contourOf(field);
    } catch (const std::exception& e) {
      assembler_->reset();  // the frame it belongs to cannot complete
      publish(machine_->onBadFrame(e.what()), field.frame_sequence(), field.header().stamp());
      return;
    }
    auto out = assembler_->add(field.frame_sequence(), field.section_id(),
                               graph::stampNanoseconds(field.header().stamp()), std::move(section), field.warming_up());
    const auto stamp = graph::stampFromNanoseconds(out.stamp_ns);
    if (out.incomplete)
      publish(machine_->onBadFrame(out.incomplete->reason), static_cast<std::uint32_t>(out.incomplete->sequence),
              stamp);
    if (out.complete)
      publish(machine_->onFrame(*out.complete), static_cast<std::uint32_t>(out.complete->sequence), stamp);
  }

  void publish(const ServoStep& step, std::uint32_t sequence, const builtin_interfaces::msg::dds_::Time_& stamp) {
    geometry::TwistStamped_ command;
    command.header().stamp(stamp);  // ties the command to its image (latency, trace)
    command.header().frame_id("probe");
    command.twist(graph::toTwistMsg(step.command));
    command_.publish(command);
    if (step.has_features) features_.publish(toFeaturesMessage(step, labels_, sequence, stamp));
    publishStatus(step);
  }

  void publishStatus(const ServoStep& step) {
    if (published_ && step.state == last_.state && step.target_id == last_.target_id && step.reason == last_.reason)
      return;
    status_.publish(toStatusMessage(step));
    last_ = step;
    published_ = true;
  }

  using Clock = std::chrono::steady_clock;

  std::string scenario_path_;
  config::Scenario scenario_;  ///< from onConfigure
  double max_frame_age_;
  double max_future_stamp_;
  std::optional<double> given_frame_timeout_;
  double frame_timeout_ = 0.0;  ///< from onConfigure: given, else 5 control periods of the scenario
  double abandon_after_silence_;
  Clock::time_point last_frame_ = Clock::now();
  bool silence_reported_ = false;
  std::optional<ServoStateMachine> machine_;  ///< from onConfigure
  std::vector<std::string> labels_;
  std::optional<pipeline::FrameAssembler> assembler_;  ///< from onConfigure: sections by id into frames
  runtime::TimerHandle announce_, watchdog_;
  ServoStep last_;
  bool published_ = false;
  runtime::Publisher<geometry::TwistStamped_> command_;
  runtime::Publisher<msgs::ServoFeatures_> features_;
  runtime::Publisher<msgs::ServoStatus_> status_;
  runtime::Subscription<msgs::ServoTarget_> target_;
  runtime::Subscription<NormalField> normals_;
};

}  // namespace
}  // namespace sonoservo::control

SONOSERVO_REGISTER_COMPONENT(sonoservo::control::Servo, "servo")
