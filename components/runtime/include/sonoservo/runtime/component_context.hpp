#pragma once
// What a component uses to talk to the world: publishers, subscriptions and timers, all bound to
// the component's own SerialExecutor and lifecycle. Components never see the transport, the
// process or the vendor.
//
// Lifecycle gating (as ROS 2 managed nodes): publishers created with PublishWhen::Active drop
// messages unless the component is Active; subscription callbacks and timers only run while it is
// Active. Samples arriving earlier wait in the subscription's keep-last mailbox (depth = QoS depth)
// and are delivered on activation, so latched data (geometry, target) is never missed.
#include <sonoservo/runtime/executor.hpp>
#include <sonoservo/runtime/fault_injection.hpp>
#include <sonoservo/runtime/intra_process_bus.hpp>
#include <sonoservo/runtime/logger.hpp>
#include <sonoservo/runtime/message_type.hpp>
#include <sonoservo/runtime/qos.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <atomic>
#include <deque>
#include <memory>
#include <string>

namespace sonoservo::runtime {

enum class PublishWhen { Active, Always };
using EventCallback = std::function<void(const TransportEvent& event)>;

/// ROS 2 name ("probe/image" or "/probe/image") -> DDS topic name ("rt/probe/image"), validated.
std::string ddsTopicName(const std::string& rosName);

namespace detail {
struct PublisherCore {
  std::string topic;
  IntraProcessBus* bus;
  const std::atomic<bool>* active;
  PublishWhen when;
  std::unique_ptr<RawWriter> writer;
  std::uint64_t handle = 0;
  bool latched = false;  ///< transient local: DDS keeps the last sample for readers that join later
  ~PublisherCore() {
    if (writer) bus->removeLocalWriter(handle);
  }
  bool allowed() const { return when == PublishWhen::Always || active->load(); }
  /// DDS matches the container's own readers too; only write when someone else listens, or, for a
  /// latched topic, may listen later.
  bool hasRemoteReaders(std::size_t localReaders) const {
    return latched || writer->matchedReaders() > static_cast<int>(localReaders);
  }
};
}  // namespace detail

template <class T>
class Publisher {
 public:
  Publisher() = default;
  explicit Publisher(std::shared_ptr<detail::PublisherCore> core) : core_(std::move(core)) {}

  /// False if dropped by the lifecycle gate. Local readers get a shared copy, remote ones the DDS sample.
  bool publish(const T& message) const {
    if (!core_->allowed()) return false;
    const std::size_t local = core_->bus->readerCount(core_->topic);  // one lookup per sample
    if (local > 0) core_->bus->deliver(core_->topic, std::make_shared<const T>(message));
    if (core_->hasRemoteReaders(local)) core_->writer->write(&message);
    return true;
  }
  /// Zero-copy for local readers.
  bool publish(std::shared_ptr<const T> message) const {
    if (!core_->allowed()) return false;
    if (core_->hasRemoteReaders(core_->bus->readerCount(core_->topic))) core_->writer->write(message.get());
    core_->bus->deliver(core_->topic, message);
    return true;
  }
  int matchedReaders() const { return core_->writer->matchedReaders(); }
  const std::string& topic() const { return core_->topic; }

 private:
  std::shared_ptr<detail::PublisherCore> core_;
};

namespace detail {
template <class T>
class SubscriptionCore : public std::enable_shared_from_this<SubscriptionCore<T>> {
 public:
  using Callback = std::function<void(const std::shared_ptr<const T>&)>;
  SubscriptionCore(std::string topic, int depth, SerialExecutor& executor, const std::atomic<bool>& active,
                   Callback callback)
      : topic_(std::move(topic)), depth_(depth), executor_(executor), active_(active), callback_(std::move(callback)) {}

  /// From any thread: through the fault gate if there is one (test aid), then into the mailbox.
  void push(std::shared_ptr<const T> sample) {
    if (!gate) return enqueue(std::move(sample));
    const auto delay = gate->admit();
    if (!delay) return;  // injected loss
    if (delay->count() == 0) return enqueue(std::move(sample));
    executor_.postAfter(*delay, [weak = this->weak_from_this(), sample = std::move(sample)]() mutable {
      if (auto self = weak.lock()) self->enqueue(std::move(sample));
    });
  }
  /// Keep the newest `depth` samples, schedule one drain on the executor.
  void enqueue(std::shared_ptr<const T> sample) {
    std::lock_guard lock(mutex_);
    mailbox_.push_back(std::move(sample));
    if (static_cast<int>(mailbox_.size()) > depth_) {
      mailbox_.pop_front();
      ++dropped_;
    }
    scheduleLocked();
  }
  void schedule() {
    std::lock_guard lock(mutex_);
    if (!mailbox_.empty()) scheduleLocked();
  }
  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

  IntraProcessBus::ReaderId busId = 0;
  IntraProcessBus* bus = nullptr;
  std::unique_ptr<InputFaultGate> gate;  ///< fault injection (test aid), usually none
  std::unique_ptr<RawReader> reader;     // destroyed first (in ~Subscription), before the mailbox

 private:
  void scheduleLocked() {
    if (drainScheduled_) return;
    drainScheduled_ = true;
    executor_.post([weak = this->weak_from_this()] {
      if (auto self = weak.lock()) self->drain();
    });
  }
  void drain() {
    for (;;) {
      std::shared_ptr<const T> next;
      {
        std::lock_guard lock(mutex_);
        if (mailbox_.empty() || !active_.load()) {
          drainScheduled_ = false;  // activation reschedules what is left
          return;
        }
        next = std::move(mailbox_.front());
        mailbox_.pop_front();
      }
      callback_(next);
    }
  }

  std::string topic_;
  int depth_;
  SerialExecutor& executor_;
  const std::atomic<bool>& active_;
  Callback callback_;
  mutable std::mutex mutex_;
  std::deque<std::shared_ptr<const T>> mailbox_;
  bool drainScheduled_ = false;
  std::uint64_t dropped_ = 0;
};
}  // namespace detail

template <class T>
class Subscription {
 public:
  Subscription() = default;
  explicit Subscription(std::shared_ptr<detail::SubscriptionCore<T>> core) : core_(std::move(core)) {}
  int matchedWriters() const { return core_->reader->matchedWriters(); }
  /// Samples replaced in the mailbox before the component got to them (slow component, keep-last).
  std::uint64_t dropped() const { return core_->dropped(); }

 private:
  std::shared_ptr<detail::SubscriptionCore<T>> core_;
};

class TimerHandle {
 public:
  TimerHandle() = default;
  TimerHandle(SerialExecutor* executor, SerialExecutor::TimerId id) : executor_(executor), id_(id) {}
  void cancel() {
    if (executor_) executor_->cancelTimer(id_);
    executor_ = nullptr;
  }

 private:
  SerialExecutor* executor_ = nullptr;
  SerialExecutor::TimerId id_ = 0;
};

class ComponentContext {
 public:
  ComponentContext(std::string componentName, Transport& transport, IntraProcessBus& bus, bool realtime,
                   FaultPlan faults = {});
  ~ComponentContext();

  template <class T>
  Publisher<T> createPublisher(const std::string& rosTopic, const QosProfile& qos,
                               PublishWhen when = PublishWhen::Active, EventCallback onEvent = {}) {
    auto core = std::make_shared<detail::PublisherCore>();
    core->topic = ddsTopicName(rosTopic);
    core->bus = &bus_;
    core->active = &active_;
    core->when = when;
    core->latched = qos.durability == QosProfile::Durability::TransientLocal;
    core->writer = transport_.createWriter(core->topic, messageType<T>(), qos, eventForwarder(std::move(onEvent)));
    core->handle = core->writer->handle();
    bus_.addLocalWriter(core->handle);
    return Publisher<T>(std::move(core));
  }

  template <class T>
  Subscription<T> createSubscription(const std::string& rosTopic, const QosProfile& qos,
                                     typename detail::SubscriptionCore<T>::Callback callback,
                                     EventCallback onEvent = {}) {
    if (!callback) throw std::invalid_argument("subscription to '" + rosTopic + "' needs a callback");
    auto core = std::make_shared<detail::SubscriptionCore<T>>(ddsTopicName(rosTopic), qos.depth, *executor_, active_,
                                                              std::move(callback));
    std::weak_ptr<detail::SubscriptionCore<T>> weak = core;
    const std::string topic = ddsTopicName(rosTopic);
    core->bus = &bus_;
    if (const InputFault* fault = faults_.forTopic(topic))
      core->gate = std::make_unique<InputFaultGate>(*fault, faults_.seed);
    core->busId = bus_.addReader(topic, [weak](const std::shared_ptr<const void>& sample) {
      if (auto self = weak.lock()) self->push(std::static_pointer_cast<const T>(sample));
    });
    core->reader = transport_.createReader(
        topic, messageType<T>(), qos,
        [weak, bus = &bus_](void* sample, const SampleMeta& meta) {
          if (bus->isLocalWriter(meta.publicationHandle)) return;  // already delivered in-process
          if (auto self = weak.lock()) self->push(std::make_shared<const T>(std::move(*static_cast<T*>(sample))));
        },
        eventForwarder(std::move(onEvent)));
    auto subscription = Subscription<T>(core);
    subscriptions_.push_back({core, [core] { core->schedule(); },
                              [core, topic] {
                                core->bus->removeReader(topic, core->busId);
                                core->reader.reset();
                              }});
    return subscription;
  }

  /// Periodic callback on this component's executor, only while Active; absolute schedule.
  TimerHandle createTimer(Nanoseconds period, std::function<void()> callback);

  const std::string& componentName() const { return componentName_; }
  bool isActive() const { return active_.load(); }
  Vendor vendor() const { return transport_.vendor(); }
  SerialExecutor& executor() { return *executor_; }
  /// "[level] [component] message" lines; `throttled` for problems that repeat at stream rate.
  Logger& logger() { return logger_; }

  // Used by Component / Container.
  void setActive(bool active);
  /// Stops callbacks and releases every endpoint (before the component is destroyed).
  void close();

 private:
  EventHandler eventForwarder(EventCallback onEvent);

  struct SubscriptionEntry {
    std::shared_ptr<void> core;
    std::function<void()> reschedule;
    std::function<void()> release;
  };
  std::string componentName_;
  Transport& transport_;
  IntraProcessBus& bus_;
  Logger logger_;  // before executor_: callbacks may log until the executor has stopped
  std::atomic<bool> active_{false};
  std::unique_ptr<SerialExecutor> executor_;
  std::vector<SubscriptionEntry> subscriptions_;
  FaultPlan faults_;
};

}  // namespace sonoservo::runtime
