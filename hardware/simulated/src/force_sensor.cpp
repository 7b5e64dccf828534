#include "sonoservo/hardware/simulated/force_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace sonoservo::hardware::simulated {
namespace {

/// splitmix64: decorrelates the generator seeds of consecutive samples.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

SimulatedForceSensor::SimulatedForceSensor(const config::ForceSensorSettings& settings) : settings_(settings) {
  settings_.validate();
}

Wrench SimulatedForceSensor::sample(const Wrench& truth, std::uint64_t index) const {
  std::mt19937_64 rng(mix(settings_.seed ^ mix(index)));
  std::normal_distribution<double> unit(0.0, 1.0);
  Wrench out;
  for (int i = 0; i < 6; ++i) {
    const bool force = i < 3;
    const double noise = (force ? settings_.force_noise : settings_.torque_noise) * unit(rng);
    const double range = force ? settings_.force_range : settings_.torque_range;
    const double value = truth[i] + settings_.bias[i] + noise;
    out[i] = std::isfinite(value) ? std::clamp(value, -range, range) : range;  // NaN truth: clipped, flagged
  }
  return out;
}

std::uint64_t SimulatedForceSensor::sampleIndex(double time) const {
  return time > 0 ? static_cast<std::uint64_t>(std::floor(time * settings_.rate + 1e-9)) : 0;
}

bool SimulatedForceSensor::saturated(const Wrench& s) const {
  for (int i = 0; i < 6; ++i)
    if (std::abs(s[i]) >= (i < 3 ? settings_.force_range : settings_.torque_range)) return true;
  return false;
}

}  // namespace sonoservo::hardware::simulated
