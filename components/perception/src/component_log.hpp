#pragma once
// One-line diagnostics of the graph's components on stderr, prefixed with the component name.
// Repeated problems are reported on their first occurrence and then every `every`-th time, so a
// 25 Hz stream of bad frames does not flood the log (the counters keep the exact numbers).
#include <cstdint>
#include <iostream>
#include <string>

namespace sonoservo::perception {

inline void logLine(const std::string& component, const std::string& message) {
  std::cerr << "[" << component << "] " << message << std::endl;
}

inline void logCounted(const std::string& component, std::uint64_t count, const std::string& message,
                       std::uint64_t every = 100) {
  if (count == 1 || count % every == 0)
    logLine(component, message + " (" + std::to_string(count) + " so far)");
}

}  // namespace sonoservo::perception
