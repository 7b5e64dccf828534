#pragma once
// Test aid: faults injected into one component's inputs and executor, to show what the graph does
// when the world misbehaves (lost images, late poses, a stalled stage). Configured per component in
// a launch file (`faults:`, components/launch/README.md); shipped launch files have none.
//
//   faults:
//     seed: 1                                   # the drops and jitter are reproducible
//     inputs:                                   # per subscribed topic (ROS name, as subscribed)
//       - {topic: probe/image, drop: 0.3}       # probability in [0, 1] that a sample is lost
//       - {topic: probe/pose, delay: 0.03, jitter: 0.02}   # s: delivered delay +- jitter later
//     stalls:                                   # the component's executor blocks (no callbacks run)
//       - {at: 3.0, duration: 1.0}              # s after activation, s
//
// Delays are applied where the sample enters the component (its mailbox), so they act the same on
// in-process and DDS deliveries and never block the DDS listener threads.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace sonoservo::runtime {

struct InputFault {
  std::string topic;  ///< DDS topic name (rt/...) after parsing
  double drop = 0;    ///< probability, [0, 1]
  double delay = 0;   ///< s, >= 0
  double jitter = 0;  ///< s, uniform in [-jitter, +jitter] around delay, clipped at 0
};

struct StallFault {
  double at = 0;        ///< s after activation
  double duration = 0;  ///< s
};

struct FaultPlan {
  std::uint64_t seed = 1;
  std::vector<InputFault> inputs;
  std::vector<StallFault> stalls;
  bool empty() const { return inputs.empty() && stalls.empty(); }
  const InputFault* forTopic(const std::string& ddsTopic) const;
};

/// Parses and validates `faults:` (null: no faults). Throws std::invalid_argument naming `where`
/// and the key (unknown keys, probabilities outside [0, 1], negative or non-finite times).
FaultPlan faultPlanFromYaml(const YAML::Node& node, const std::string& where);

/// One subscription's gate, called from DDS listener threads: drop the sample, or deliver it after
/// the returned delay (zero: now).
class InputFaultGate {
 public:
  InputFaultGate(InputFault fault, std::uint64_t seed);
  std::optional<std::chrono::nanoseconds> admit();
  std::uint64_t dropped() const;

 private:
  InputFault fault_;
  mutable std::mutex mutex_;
  std::mt19937_64 random_;
  std::uint64_t dropped_ = 0;
};

}  // namespace sonoservo::runtime
