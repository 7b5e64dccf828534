#pragma once
// The graph's one logger: lines "[level] [name] message" on stderr, one write per line from any
// thread, named after the component (or runtime subsystem) that speaks. Components get theirs from
// ComponentContext::logger(). A problem that repeats at stream rate (a bad frame at 25 Hz, a stale
// command at 500 Hz) goes through `throttled`: its first occurrence is printed, then at most one
// line per period with the number of repeats left out, so the log stays readable and exact.
// SONOSERVO_LOG_LEVEL=debug|info|warn|error (default info) drops the lines below it.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

namespace sonoservo::runtime {

enum class LogLevel { Debug, Info, Warn, Error };

std::string_view toString(LogLevel level);
/// The level of SONOSERVO_LOG_LEVEL (read once); Info when unset; throws std::invalid_argument
/// naming the variable for any other value.
LogLevel configuredLogLevel();

class Logger {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  using Sink = std::function<void(const std::string& line)>;  ///< one complete line, with '\n'

  /// Default sink: stderr; default clock: steady_clock; default level: configuredLogLevel().
  explicit Logger(std::string name, Sink sink = {}, Clock clock = {});
  Logger(std::string name, LogLevel minimum, Sink sink = {}, Clock clock = {});

  void log(LogLevel level, std::string_view message);
  void debug(std::string_view message) { log(LogLevel::Debug, message); }
  void info(std::string_view message) { log(LogLevel::Info, message); }
  void warn(std::string_view message) { log(LogLevel::Warn, message); }
  void error(std::string_view message) { log(LogLevel::Error, message); }

  /// `message` under `key`: printed the first time, then at most once per `period`, with
  /// " (N more since the last report)" when occurrences were left out in between.
  void throttled(LogLevel level, std::string_view key, std::string_view message,
                 std::chrono::nanoseconds period = std::chrono::seconds(1));

  const std::string& name() const { return name_; }

 private:
  struct Throttle {
    std::chrono::steady_clock::time_point last;
    std::uint64_t suppressed = 0;
  };
  void write(LogLevel level, std::string_view message);

  std::string name_;
  LogLevel minimum_;
  Sink sink_;
  Clock clock_;
  std::mutex mutex_;
  std::map<std::string, Throttle, std::less<>> throttles_;
};

/// The runtime's own logger ("runtime"): transports, executors and containers outside a component.
Logger& runtimeLogger();

}  // namespace sonoservo::runtime
