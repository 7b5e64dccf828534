#include <sonoservo/runtime/component_context.hpp>

#include <thread>

namespace sonoservo::runtime {

std::string ddsTopicName(const std::string& rosName) {
  const std::string relative = !rosName.empty() && rosName.front() == '/' ? rosName.substr(1) : rosName;
  std::string topic = "rt/" + relative;  // ROS 2's prefix for topics, so ROS 2 tools see the same names
  validateTopicName(topic);
  return topic;
}

ComponentContext::ComponentContext(std::string componentName, Transport& transport, IntraProcessBus& bus, bool realtime,
                                   FaultPlan faults)
    : componentName_(std::move(componentName)),
      transport_(transport),
      bus_(bus),
      logger_(componentName_),
      faults_(std::move(faults)) {
  SerialExecutor::Options options;
  options.name = componentName_;
  options.realtime = realtime;
  options.onError = [this](const std::string& what) { logger_.error("callback failed: " + what); };
  executor_ = std::make_unique<SerialExecutor>(std::move(options));
}

ComponentContext::~ComponentContext() { close(); }

TimerHandle ComponentContext::createTimer(Nanoseconds period, std::function<void()> callback) {
  if (!callback) throw std::invalid_argument("timer of component '" + componentName_ + "' needs a callback");
  const auto id = executor_->addTimer(period, [this, callback = std::move(callback)] {
    if (active_.load()) callback();
  });
  return TimerHandle(executor_.get(), id);
}

void ComponentContext::setActive(bool active) {
  active_.store(active);
  if (!active) return;
  for (auto& entry : subscriptions_) entry.reschedule();  // deliver what arrived while inactive
  for (const StallFault& stall : faults_.stalls)          // injected: the whole component stops responding
    executor_->postAfter(std::chrono::nanoseconds(static_cast<std::int64_t>(stall.at * 1e9)),
                         [this, duration = stall.duration] {
                           logger_.warn("injected stall of " + std::to_string(duration) + " s");
                           std::this_thread::sleep_for(std::chrono::duration<double>(duration));
                         });
}

void ComponentContext::close() {
  active_.store(false);
  executor_->stop();
  for (auto& entry : subscriptions_) entry.release();
  subscriptions_.clear();
}

EventHandler ComponentContext::eventForwarder(EventCallback onEvent) {
  if (!onEvent) return {};
  // Events arrive on DDS threads; the component sees them on its own executor like everything else.
  auto shared = std::make_shared<EventCallback>(std::move(onEvent));
  return [executor = executor_.get(), shared](const TransportEvent& event) {
    executor->post([shared, event] { (*shared)(event); });
  };
}

}  // namespace sonoservo::runtime
