#pragma once
// A simulated force/torque sensor between flange and probe (scenario `force_sensor:`,
// config::ForceSensorSettings): each sample is the true wrench plus a constant bias plus white
// Gaussian noise, each axis clamped to the sensor's range (saturation). Sample k's noise depends
// only on the seed and k, so a run is reproducible however often it is sampled.
#include <cstdint>

#include "sonoservo/config/world_config.hpp"
#include "sonoservo/hardware/robot_driver.hpp"

namespace sonoservo::hardware::simulated {

class SimulatedForceSensor {
 public:
  /// Throws config::ConfigError (settings.validate()).
  explicit SimulatedForceSensor(const config::ForceSensorSettings& settings);

  /// Sample `index` (taken at index / rate s) of a sensor under the true wrench `truth` (probe
  /// frame, N and N m).
  Wrench sample(const Wrench& truth, std::uint64_t index) const;
  /// The index of the last sample taken at or before `time` (s >= 0).
  std::uint64_t sampleIndex(double time) const;
  /// True when some axis of `sample` is at its range (the reading is clipped).
  bool saturated(const Wrench& sample) const;
  const config::ForceSensorSettings& settings() const { return settings_; }

 private:
  config::ForceSensorSettings settings_;
};

}  // namespace sonoservo::hardware::simulated
