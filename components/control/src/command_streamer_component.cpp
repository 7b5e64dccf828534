// The `command_streamer` component: publishes robot/cmd_twist at the robot rate from the latest
// frame-rate servo command (CommandShaper, DDS-free: acceleration limits, ramp to zero when
// commands stop). Run it with `realtime: true` so its timer thread gets SCHED_FIFO when allowed.
//
// Parameters: rate (Hz, default 500, 1..1000), timeout (s, default 0.1: 2.5 frames at 25 Hz),
// max_linear_acceleration (m/s^2, 1.0), max_angular_acceleration (rad/s^2, 10.0),
// input (topic, default servo/cmd_twist).
#include <sonoservo/runtime/component_registry.hpp>

#include <chrono>

#include "message_conversion.hpp"
#include "sonoservo/pipeline/command_shaper.hpp"

namespace sonoservo::control {

using pipeline::CommandShaper;
using pipeline::ShaperSettings;
namespace {

using runtime::ComponentOptions;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }

ShaperSettings shaperSettings(runtime::Parameters& p) {
  ShaperSettings s;
  s.timeout = p.declare<double>("timeout", 0.1, runtime::check::positive<double>());
  s.max_linear_acceleration = p.declare<double>("max_linear_acceleration", 1.0, runtime::check::positive<double>());
  s.max_angular_acceleration = p.declare<double>("max_angular_acceleration", 10.0, runtime::check::positive<double>());
  return s;
}

class CommandStreamer : public runtime::Component {
 public:
  explicit CommandStreamer(const ComponentOptions& options)
      : Component(options),
        rate_(options.parameters.declare<double>("rate", 500.0, runtime::check::inRange(1.0, 1000.0))),
        shaper_(shaperSettings(options.parameters)),
        output_(context().createPublisher<geometry::TwistStamped_>("robot/cmd_twist", runtime::qos::command(rate_))),
        input_(context().createSubscription<geometry::TwistStamped_>(
            options.parameters.declare<std::string>("input", "servo/cmd_twist", runtime::check::notEmpty()),
            runtime::qos::stream(), [this](const std::shared_ptr<const geometry::TwistStamped_>& t) {
              shaper_.setCommand(graph::fromTwistMsg(t->twist()), seconds(Clock::now()));
            })) {
    timer_ = context().createTimer(
        std::chrono::duration_cast<runtime::Nanoseconds>(std::chrono::duration<double>(1.0 / rate_)),
        [this] { tick(); });
  }

 protected:
  void onDeactivate() override {
    // Publishers are closed now; the robot's watchdog stops it on command freshness (deadline).
  }

 private:
  void tick() {
    geometry::TwistStamped_ command;
    command.header().stamp(graph::nowMsg());  // freshness: the robot stops on old stamps
    command.header().frame_id("probe");
    command.twist(graph::toTwistMsg(shaper_.step(seconds(Clock::now()))));
    output_.publish(command);
  }

  double rate_;
  CommandShaper shaper_;
  runtime::Publisher<geometry::TwistStamped_> output_;
  runtime::Subscription<geometry::TwistStamped_> input_;
  runtime::TimerHandle timer_;
};

}  // namespace
}  // namespace sonoservo::control

SONOSERVO_REGISTER_COMPONENT(sonoservo::control::CommandStreamer, "command_streamer")
