#include <sonoservo/runtime/fault_injection.hpp>
#include <sonoservo/runtime/component_context.hpp>

#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

namespace sonoservo::runtime {

namespace {

void allowOnly(const YAML::Node& node, const std::string& where, const std::set<std::string>& keys) {
  if (!node.IsMap()) throw std::invalid_argument(where + ": expected a map");
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (!keys.count(key)) {
      std::string allowed;
      for (const auto& k : keys) allowed += (allowed.empty() ? "" : ", ") + k;
      throw std::invalid_argument(where + "." + key + ": unknown key (allowed here: " + allowed + ")");
    }
  }
}

double number(const YAML::Node& node, const std::string& where, double low, double high) {
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": expected a number");
  }
  if (!std::isfinite(value) || value < low || value > high)
    throw std::invalid_argument(where + ": must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return value;
}

constexpr double kMaxSeconds = 3600;  // a fault longer than an hour is a typo

InputFault parseInput(const YAML::Node& node, const std::string& where) {
  allowOnly(node, where, {"topic", "drop", "delay", "jitter"});
  if (!node["topic"]) throw std::invalid_argument(where + ".topic: required");
  InputFault f;
  try {
    f.topic = ddsTopicName(node["topic"].as<std::string>());
  } catch (const std::exception& e) {
    throw std::invalid_argument(where + ".topic: " + e.what());
  }
  if (node["drop"]) f.drop = number(node["drop"], where + ".drop", 0, 1);
  if (node["delay"]) f.delay = number(node["delay"], where + ".delay", 0, kMaxSeconds);
  if (node["jitter"]) f.jitter = number(node["jitter"], where + ".jitter", 0, kMaxSeconds);
  return f;
}

StallFault parseStall(const YAML::Node& node, const std::string& where) {
  allowOnly(node, where, {"at", "duration"});
  if (!node["at"] || !node["duration"]) throw std::invalid_argument(where + ": needs at and duration (s)");
  return {number(node["at"], where + ".at", 0, kMaxSeconds),
          number(node["duration"], where + ".duration", 0, kMaxSeconds)};
}

}  // namespace

const InputFault* FaultPlan::forTopic(const std::string& ddsTopic) const {
  for (const auto& f : inputs)
    if (f.topic == ddsTopic) return &f;
  return nullptr;
}

FaultPlan faultPlanFromYaml(const YAML::Node& node, const std::string& where) {
  FaultPlan plan;
  if (!node || node.IsNull()) return plan;
  allowOnly(node, where, {"seed", "inputs", "stalls"});
  if (node["seed"]) plan.seed = static_cast<std::uint64_t>(number(node["seed"], where + ".seed", 0, 4294967295.0));
  const auto list = [&](const char* key, const std::function<void(const YAML::Node&, const std::string&)>& each) {
    const YAML::Node items = node[key];
    if (!items) return;
    if (!items.IsSequence()) throw std::invalid_argument(where + "." + key + ": expected a list");
    for (std::size_t i = 0; i < items.size(); ++i) each(items[i], where + "." + key + "[" + std::to_string(i) + "]");
  };
  list("inputs", [&](const YAML::Node& n, const std::string& w) {
    InputFault f = parseInput(n, w);
    if (plan.forTopic(f.topic)) throw std::invalid_argument(w + ".topic: " + f.topic + " is listed twice");
    plan.inputs.push_back(std::move(f));
  });
  list("stalls", [&](const YAML::Node& n, const std::string& w) { plan.stalls.push_back(parseStall(n, w)); });
  return plan;
}

InputFaultGate::InputFaultGate(InputFault fault, std::uint64_t seed) : fault_(std::move(fault)), random_(seed) {}

std::optional<std::chrono::nanoseconds> InputFaultGate::admit() {
  std::lock_guard lock(mutex_);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (fault_.drop > 0 && unit(random_) < fault_.drop) {
    ++dropped_;
    return std::nullopt;
  }
  double delay = fault_.delay;
  if (fault_.jitter > 0) delay += fault_.jitter * (2 * unit(random_) - 1);
  return std::chrono::nanoseconds(static_cast<std::int64_t>(std::max(0.0, delay) * 1e9));
}

std::uint64_t InputFaultGate::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace sonoservo::runtime
