#include "sonoservo/robot/robot_driver_component.hpp"

#include <chrono>
#include <cmath>

#include "sonoservo/graph/message_conversions.hpp"

namespace sonoservo::robot {

namespace gm = geometry_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;
using sonoservo_msgs::msg::RobotState_Constants::MODE_ACTIVE;
using sonoservo_msgs::msg::RobotState_Constants::MODE_FAULT;
using sonoservo_msgs::msg::RobotState_Constants::MODE_INACTIVE;
using sonoservo_msgs::msg::RobotState_Constants::MODE_WATCHDOG_STOP;

namespace {

uint8_t modeConstant(RobotMode mode) {
  switch (mode) {
    case RobotMode::Disabled: return MODE_INACTIVE;
    case RobotMode::Active: return MODE_ACTIVE;
    case RobotMode::WatchdogStop: return MODE_WATCHDOG_STOP;
    case RobotMode::Fault: return MODE_FAULT;
  }
  return MODE_FAULT;
}

std::uint8_t forcePhaseConstant(ForcePhase phase) {
  namespace c = sonoservo_msgs::msg::ForceStatus_Constants;
  switch (phase) {
    case ForcePhase::Approach: return c::PHASE_APPROACH;
    case ForcePhase::Track: return c::PHASE_TRACK;
    case ForcePhase::Retract: return c::PHASE_RETRACT;
    case ForcePhase::Rest: return c::PHASE_REST;
  }
  return c::PHASE_REST;
}

/// The loop's clock: seconds on std::chrono::steady_clock.
double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

RobotLoop makeLoop(RobotDriverSetup& setup) {
  RobotLoopSettings loop;
  loop.command_timeout = setup.settings.command_timeout;
  return RobotLoop(std::move(setup.driver), loop);
}

}  // namespace

RobotDriverComponent::RobotDriverComponent(const runtime::ComponentOptions& options, RobotDriverSetup setup)
    : Component(options),
      settings_(setup.settings),
      loop_(makeLoop(setup)),
      state_(context().createPublisher<so::RobotState_>("robot/state", runtime::qos::robotState(),
                                                        runtime::PublishWhen::Always)),
      probe_pose_(context().createPublisher<gm::PoseStamped_>("robot/probe_pose", runtime::qos::robotState(),
                                                              runtime::PublishWhen::Always)),
      wrench_(context().createPublisher<gm::WrenchStamped_>("robot/wrench", runtime::qos::robotState(),
                                                            runtime::PublishWhen::Always)),
      force_status_(context().createPublisher<so::ForceStatus_>("robot/force_status", runtime::qos::robotState(),
                                                                runtime::PublishWhen::Always)),
      command_(context().createSubscription<gm::TwistStamped_>(
          "robot/cmd_twist", runtime::qos::command(settings_.command_rate),
          [this](const std::shared_ptr<const gm::TwistStamped_>& c) { onCommand(*c); },
          [this](const runtime::TransportEvent& event) {
            if (event.kind == runtime::TransportEvent::Kind::DeadlineMissed) ++deadline_misses_;
          })) {}

RobotDriverComponent::~RobotDriverComponent() = default;

void RobotDriverComponent::require(const hardware::Status& status, const char* transition) {
  if (!status.ok())
    throw std::runtime_error("component '" + name() + "': robot " + transition + " failed: " + status.error);
}

void RobotDriverComponent::onConfigure() {
  require(loop_.configure(), "configure");
  last_cycle_ = 0.0;
  force_fault_.clear();
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / settings_.state_rate));
  // The executor's own timer, not context().createTimer(): the loop runs while inactive too (an
  // inactive robot is brought to rest and its state published).
  state_timer_ = context().executor().addTimer(period, [this] { controlCycle(); });
  controlCycle();
}

void RobotDriverComponent::onActivate() {
  require(loop_.activate(), "activate");
  force_fault_.clear();
  logger().info(loop_.driver().name() + " robot enabled: following robot/cmd_twist" +
                (loop_.settings().force ? " under force control (approach first)" : ""));
}

void RobotDriverComponent::onDeactivate() {
  require(loop_.deactivate(), "deactivate");
  controlCycle();
  logger().info(loop_.driver().name() + " robot disabled: motion refused");
}

void RobotDriverComponent::onCleanup() {
  stopStateTimer();
  loop_.cleanup();
}

void RobotDriverComponent::onShutdown() {
  if (loop_.driver().active()) loop_.deactivate();
  stopStateTimer();
}

void RobotDriverComponent::stopStateTimer() {
  if (state_timer_ != 0) context().executor().cancelTimer(state_timer_);
  state_timer_ = 0;
}

void RobotDriverComponent::onCommand(const gm::TwistStamped_& command) {
  const Twist twist = graph::fromTwistMsg(command.twist());  // converted once per command (500 Hz - 1 kHz)
  if (!twist.allFinite()) {
    logger().throttled(runtime::LogLevel::Warn, "non-finite command",
                       "rejected a non-finite twist command (" + std::to_string(++invalid_) + " so far)");
    return;
  }
  // A command may be neither older nor further ahead than the watchdog's timeout.
  if (const auto problem =
          graph::stampProblem(command.header().stamp(), settings_.command_timeout, settings_.command_timeout)) {
    logger().throttled(runtime::LogLevel::Warn, "rejected command",
                       "rejected a command: " + *problem + " (" + std::to_string(++stale_) + " so far)");
    return;
  }
  if (!loop_.submit(twist, steadySeconds())) {
    ++refused_;
    return;
  }
  last_command_stamp_ = command.header().stamp();
  ++accepted_;
}

void RobotDriverComponent::controlCycle() {
  const double now = steadySeconds();
  const double period = last_cycle_ > 0.0 ? now - last_cycle_ : 1.0 / settings_.state_rate;
  last_cycle_ = now;
  const bool faulted_before = loop_.state().mode == RobotMode::Fault;
  const RobotLoopState& s = loop_.cycle(now, period);
  if (s.mode == RobotMode::Fault && !faulted_before) {
    ++faults_;
    logger().error(s.fault + ": robot at rest until configured again");
  }
  if (s.force_fault != force_fault_) {
    force_fault_ = s.force_fault;
    if (!force_fault_.empty()) logger().error("force loop: " + force_fault_);
  }
  publishState(s);
}

void RobotDriverComponent::publishState(const RobotLoopState& s) {
  const auto stamp = graph::nowMsg();
  so::RobotState_ state;
  state.header().stamp(stamp);
  state.header().frame_id("world");
  state.mode(modeConstant(s.mode));
  state.probe_pose(graph::toPoseMsg(s.reading.world_T_probe));
  state.probe_twist(graph::toTwistMsg(s.reading.twist));
  state.commanded_twist(graph::toTwistMsg(s.commanded));
  state.last_command_stamp(last_command_stamp_);
  if (s.reading.wrench) state.wrench(graph::toWrenchMsg(*s.reading.wrench));
  state_.publish(state);
  gm::PoseStamped_ pose;
  pose.header() = state.header();
  pose.pose(state.probe_pose());
  probe_pose_.publish(pose);
  publishForce(s, stamp);
  afterCycle(stamp);
  ++states_;
}

void RobotDriverComponent::publishForce(const RobotLoopState& s, const builtin_interfaces::msg::dds_::Time_& stamp) {
  if (s.reading.wrench) {
    gm::WrenchStamped_ wrench;
    wrench.header().stamp(stamp);
    wrench.header().frame_id("probe");
    wrench.wrench(graph::toWrenchMsg(*s.reading.wrench));
    wrench_.publish(wrench);
  }
  const auto& force = loop_.settings().force;
  if (!force) return;
  so::ForceStatus_ status;
  status.header().stamp(stamp);
  // "probe#<cycle>", as images carry their frame sequence: a reader tells a lost sample from a late cycle.
  status.header().frame_id(graph::frameIdWithSequence(static_cast<std::uint32_t>(states_.load())));
  status.phase(forcePhaseConstant(s.force ? s.force->phase : ForcePhase::Approach));
  status.axis(static_cast<std::uint8_t>(force->axis));
  status.force(s.force ? s.force->force : std::nan(""));
  status.desired(force->desired);
  status.vision_paused(s.force && s.force->vision_paused);
  status.fault(s.force_fault);
  force_status_.publish(status);
}

}  // namespace sonoservo::robot
