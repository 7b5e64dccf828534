#pragma once
// One thread that runs a component's callbacks in order: subscription deliveries, timers and
// lifecycle transitions. Every component gets its own SerialExecutor, so component code needs no
// locks and a slow component (segmentation) only delays itself, never the command streamer.
// Timers keep an absolute schedule (no drift); a tick that is late by more than a period is skipped
// (counted as an overrun) rather than fired in a burst.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace sonoservo::runtime {

class SerialExecutor {
 public:
  using Clock = std::chrono::steady_clock;
  using TimerId = std::uint64_t;
  /// Called with a description when a callback throws; the executor keeps running.
  using ErrorHandler = std::function<void(const std::string& what)>;

  struct Options {
    std::string name = "executor";
    bool realtime = false;  ///< try SCHED_FIFO (needs CAP_SYS_NICE / rtprio limit); falls back silently
    ErrorHandler onError;
  };

  explicit SerialExecutor(Options options);
  ~SerialExecutor();  ///< stop()
  /// Drops pending work, joins the thread; later posts are ignored. Idempotent; not from the executor thread.
  void stop();
  SerialExecutor(const SerialExecutor&) = delete;
  SerialExecutor& operator=(const SerialExecutor&) = delete;

  /// Thread-safe; never blocks for long (used from DDS listener threads). False once stopped.
  bool post(std::function<void()> task);
  /// Runs `task` on the executor and waits; rethrows its exception. Runs inline if called from the executor.
  void runSync(const std::function<void()>& task);

  TimerId addTimer(std::chrono::nanoseconds period, std::function<void()> callback);
  /// Runs `task` once, `delay` from now (a one-shot timer; delayed deliveries of fault injection).
  /// False once stopped.
  bool postAfter(std::chrono::nanoseconds delay, std::function<void()> task);
  void cancelTimer(TimerId id);

  bool realtimeGranted() const { return realtimeGranted_; }
  std::uint64_t timerOverruns() const;
  bool onExecutorThread() const { return std::this_thread::get_id() == thread_.get_id(); }

 private:
  struct Timer {
    std::chrono::nanoseconds period;
    Clock::time_point next;
    std::function<void()> callback;
    bool oneShot = false;
  };
  void run();
  void runGuarded(const std::function<void()>& task);
  bool fireDueTimer(std::unique_lock<std::mutex>& lock);

  Options options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  std::map<TimerId, Timer> timers_;
  TimerId nextTimerId_ = 1;
  std::uint64_t overruns_ = 0;
  bool stopping_ = false;
  bool realtimeGranted_ = false;
  std::thread thread_;
};

}  // namespace sonoservo::runtime
