#include <sonoservo/runtime/logger.hpp>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace sonoservo::runtime {

std::string_view toString(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warn: return "warn";
    case LogLevel::Error: return "error";
  }
  return "info";
}

namespace {

LogLevel parseLevel(const char* text) {
  if (!text || !*text) return LogLevel::Info;
  for (LogLevel level : {LogLevel::Debug, LogLevel::Info, LogLevel::Warn, LogLevel::Error})
    if (toString(level) == text) return level;
  throw std::invalid_argument(std::string("SONOSERVO_LOG_LEVEL: '") + text + "' is not debug, info, warn or error");
}

void toStderr(const std::string& line) {
  std::fwrite(line.data(), 1, line.size(), stderr);  // one call: lines of two threads never interleave
  std::fflush(stderr);
}

}  // namespace

LogLevel configuredLogLevel() {
  static const LogLevel level = parseLevel(std::getenv("SONOSERVO_LOG_LEVEL"));
  return level;
}

Logger::Logger(std::string name, Sink sink, Clock clock)
    : Logger(std::move(name), configuredLogLevel(), std::move(sink), std::move(clock)) {}

Logger::Logger(std::string name, LogLevel minimum, Sink sink, Clock clock)
    : name_(std::move(name)),
      minimum_(minimum),
      sink_(sink ? std::move(sink) : Sink(toStderr)),
      clock_(clock ? std::move(clock) : Clock([] { return std::chrono::steady_clock::now(); })) {}

void Logger::log(LogLevel level, std::string_view message) {
  if (level < minimum_) return;
  std::lock_guard lock(mutex_);
  write(level, message);
}

void Logger::throttled(LogLevel level, std::string_view key, std::string_view message,
                       std::chrono::nanoseconds period) {
  if (level < minimum_) return;
  std::lock_guard lock(mutex_);
  const auto now = clock_();
  auto found = throttles_.find(key);
  if (found == throttles_.end()) {
    throttles_.emplace(std::string(key), Throttle{now, 0});
    write(level, message);
    return;
  }
  Throttle& t = found->second;
  if (now - t.last < period) {
    ++t.suppressed;
    return;
  }
  std::string line(message);
  if (t.suppressed > 0) line += " (" + std::to_string(t.suppressed) + " more since the last report)";
  t = Throttle{now, 0};
  write(level, line);
}

Logger& runtimeLogger() {
  static Logger logger("runtime");
  return logger;
}

void Logger::write(LogLevel level, std::string_view message) {
  std::string line;
  line.reserve(message.size() + name_.size() + 12);
  line.append("[").append(toString(level)).append("] [").append(name_).append("] ").append(message).append("\n");
  sink_(line);
}

}  // namespace sonoservo::runtime
