#include "sonoservo/robot/robot_driver_component.hpp"

#include <iostream>

#include "sonoservo/graph/message_conversions.hpp"

namespace sonoservo::robot {

namespace gm = geometry_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;
using sonoservo_msgs::msg::RobotState_Constants::MODE_ACTIVE;
using sonoservo_msgs::msg::RobotState_Constants::MODE_INACTIVE;
using sonoservo_msgs::msg::RobotState_Constants::MODE_WATCHDOG_STOP;

namespace {

uint8_t modeConstant(hardware::RobotMode mode) {
  switch (mode) {
    case hardware::RobotMode::Disabled: return MODE_INACTIVE;
    case hardware::RobotMode::Active: return MODE_ACTIVE;
    case hardware::RobotMode::WatchdogStop: return MODE_WATCHDOG_STOP;
  }
  return MODE_INACTIVE;
}

}  // namespace

RobotDriverComponent::RobotDriverComponent(const runtime::ComponentOptions& options, RobotDriverSetup setup)
    : Component(options),
      settings_(setup.settings),
      driver_(std::move(setup.driver)),
      state_(context().createPublisher<so::RobotState_>("robot/state", runtime::qos::robotState(),
                                                        runtime::PublishWhen::Always)),
      probe_pose_(context().createPublisher<gm::PoseStamped_>("robot/probe_pose", runtime::qos::robotState(),
                                                              runtime::PublishWhen::Always)),
      command_(context().createSubscription<gm::TwistStamped_>(
          "robot/cmd_twist", runtime::qos::command(settings_.command_rate),
          [this](const std::shared_ptr<const gm::TwistStamped_>& c) { onCommand(*c); },
          [this](const runtime::TransportEvent& event) {
            if (event.kind == runtime::TransportEvent::Kind::DeadlineMissed) ++deadline_misses_;
          })) {
  if (!driver_) throw std::invalid_argument("component '" + name() + "': no robot driver");
}

RobotDriverComponent::~RobotDriverComponent() = default;

void RobotDriverComponent::onConfigure() {
  driver_->disable();
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / settings_.state_rate));
  // The executor's own timer, not context().createTimer(): the state is published while inactive too.
  state_timer_ = context().executor().addTimer(period, [this] { publishState(); });
  publishState();
}

void RobotDriverComponent::onActivate() {
  driver_->enable();
  logger().info(driver_->name() + " robot enabled: following robot/cmd_twist");
}

void RobotDriverComponent::onDeactivate() {
  driver_->disable();
  publishState();
  logger().info(driver_->name() + " robot disabled: motion refused");
}

void RobotDriverComponent::onCleanup() { stopStateTimer(); }

void RobotDriverComponent::onShutdown() {
  driver_->disable();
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
  if (const auto problem = graph::stampProblem(command.header().stamp(), settings_.command_timeout, settings_.command_timeout)) {
    logger().throttled(runtime::LogLevel::Warn, "rejected command",
                       "rejected a command: " + *problem + " (" + std::to_string(++stale_) + " so far)");
    return;
  }
  if (!driver_->writeCommand(twist)) {
    ++refused_;
    return;
  }
  last_command_stamp_ = command.header().stamp();
  ++accepted_;
}

void RobotDriverComponent::publishState() {
  const hardware::RobotState s = driver_->read();
  const auto stamp = graph::nowMsg();
  so::RobotState_ state;
  state.header().stamp(stamp);
  state.header().frame_id("world");
  state.mode(modeConstant(s.mode));
  state.probe_pose(graph::toPoseMsg(s.world_T_probe));
  state.probe_twist(graph::toTwistMsg(s.twist));
  state.commanded_twist(graph::toTwistMsg(s.commanded));
  state.last_command_stamp(last_command_stamp_);
  state_.publish(state);
  gm::PoseStamped_ pose;
  pose.header() = state.header();
  pose.pose(state.probe_pose());
  probe_pose_.publish(pose);
  ++states_;
}

}  // namespace sonoservo::robot
