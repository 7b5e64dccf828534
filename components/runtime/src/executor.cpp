#include <sonoservo/runtime/executor.hpp>

#include <pthread.h>
#include <sched.h>

#include <exception>
#include <future>
#include <sonoservo/runtime/logger.hpp>
#include <memory>
#include <stdexcept>

namespace sonoservo::runtime {

namespace {
bool tryRealtimePriority() {
  sched_param param{};
  param.sched_priority = sched_get_priority_min(SCHED_FIFO) + 10;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
}
}  // namespace

SerialExecutor::SerialExecutor(Options options) : options_(std::move(options)) {
  std::promise<bool> started;
  auto granted = started.get_future();
  thread_ = std::thread([this, &started] {
    pthread_setname_np(pthread_self(), options_.name.substr(0, 15).c_str());
    started.set_value(options_.realtime && tryRealtimePriority());
    run();
  });
  realtimeGranted_ = granted.get();
}

SerialExecutor::~SerialExecutor() { stop(); }

void SerialExecutor::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  tasks_.clear();
  timers_.clear();
}

bool SerialExecutor::post(std::function<void()> task) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    tasks_.push_back(std::move(task));
  }
  wake_.notify_one();
  return true;
}

void SerialExecutor::runSync(const std::function<void()>& task) {
  if (onExecutorThread()) return task();
  // The task is owned by the queued lambda: if stop() drops it unrun, the future reports a broken
  // promise instead of waiting forever.
  auto packaged = std::make_shared<std::packaged_task<void()>>(task);
  auto done = packaged->get_future();
  if (!post([packaged] { (*packaged)(); })) throw std::runtime_error("executor '" + options_.name + "' is stopped");
  try {
    done.get();
  } catch (const std::future_error&) {
    throw std::runtime_error("executor '" + options_.name + "' stopped before running the task");
  }
}

SerialExecutor::TimerId SerialExecutor::addTimer(std::chrono::nanoseconds period, std::function<void()> callback) {
  if (period.count() <= 0) throw std::invalid_argument("timer period must be positive");
  TimerId id;
  {
    std::lock_guard lock(mutex_);
    id = nextTimerId_++;
    timers_[id] = Timer{period, Clock::now() + period, std::move(callback)};
  }
  wake_.notify_one();
  return id;
}

bool SerialExecutor::postAfter(std::chrono::nanoseconds delay, std::function<void()> task) {
  if (delay.count() <= 0) return post(std::move(task));
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    timers_[nextTimerId_++] = Timer{delay, Clock::now() + delay, std::move(task), true};
  }
  wake_.notify_one();
  return true;
}

void SerialExecutor::cancelTimer(TimerId id) {
  std::lock_guard lock(mutex_);
  timers_.erase(id);
}

std::uint64_t SerialExecutor::timerOverruns() const {
  std::lock_guard lock(mutex_);
  return overruns_;
}

void SerialExecutor::runGuarded(const std::function<void()>& task) {
  try {
    task();
  } catch (const std::exception& error) {
    if (options_.onError)
      options_.onError(error.what());
    else
      runtimeLogger().error("[" + options_.name + "] callback threw: " + error.what());
  }
}

// Fires the earliest due timer (unlocking around the callback); false if none is due.
bool SerialExecutor::fireDueTimer(std::unique_lock<std::mutex>& lock) {
  const auto now = Clock::now();
  auto due = timers_.end();
  for (auto it = timers_.begin(); it != timers_.end(); ++it)
    if (it->second.next <= now && (due == timers_.end() || it->second.next < due->second.next)) due = it;
  if (due == timers_.end()) return false;
  Timer& timer = due->second;
  if (timer.oneShot) {
    auto task = std::move(timer.callback);
    timers_.erase(due);
    lock.unlock();
    runGuarded(task);
    lock.lock();
    return true;
  }
  timer.next += timer.period;
  if (timer.next <= now) {  // more than a period late: skip the missed ticks, keep the phase
    const auto missed = (now - timer.next) / timer.period + 1;
    overruns_ += static_cast<std::uint64_t>(missed);
    timer.next += missed * timer.period;
  }
  auto callback = timer.callback;  // the timer may be cancelled while it runs
  lock.unlock();
  runGuarded(callback);
  lock.lock();
  return true;
}

void SerialExecutor::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    if (fireDueTimer(lock)) continue;  // timers first: the high-rate stream must not wait behind work
    if (!tasks_.empty()) {
      auto task = std::move(tasks_.front());
      tasks_.pop_front();
      lock.unlock();
      runGuarded(task);
      lock.lock();
      continue;
    }
    auto next = Clock::time_point::max();
    for (const auto& [id, timer] : timers_) next = std::min(next, timer.next);
    if (next == Clock::time_point::max())
      wake_.wait(lock);
    else
      wake_.wait_until(lock, next);
  }
}

}  // namespace sonoservo::runtime
