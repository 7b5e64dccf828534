// Checks of the simulated world's device settings (contact body, force sensor): called by the
// parsers, and by the devices that take them (a setting built in code is checked as well).
#include <cmath>
#include <string>

#include "sonoservo/config/config_error.hpp"
#include "sonoservo/config/world_config.hpp"

namespace sonoservo::config {
namespace {

void positive(double value, const std::string& key) {
  if (!(std::isfinite(value) && value > 0)) throw ConfigError(key + ": must be a finite number > 0");
}
void nonNegative(double value, const std::string& key) {
  if (!(std::isfinite(value) && value >= 0)) throw ConfigError(key + ": must be a finite number >= 0");
}

}  // namespace

void ContactSettings::validate() const {
  if (!point.allFinite()) throw ConfigError("contact.plane.point: must be finite (m)");
  if (!normal.allFinite() || std::abs(normal.norm() - 1.0) > 1e-9)
    throw ConfigError("contact.plane.normal: must be a unit vector (the skin's outward normal)");
  positive(stiffness, "contact.stiffness");
  nonNegative(damping, "contact.damping");
  positive(face_width, "contact.face_width");
  if (stiffness > 1e7) throw ConfigError("contact.stiffness: at most 1e7 N/m");
  if (damping > 1e5) throw ConfigError("contact.damping: at most 1e5 N s/m");
  if (face_width > 0.5) throw ConfigError("contact.face_width: at most 0.5 m");
}

void ForceSensorSettings::validate() const {
  positive(rate, "force_sensor.rate");
  if (rate > 1e5) throw ConfigError("force_sensor.rate: at most 100000 Hz");
  nonNegative(force_noise, "force_sensor.force_noise");
  nonNegative(torque_noise, "force_sensor.torque_noise");
  positive(force_range, "force_sensor.force_range");
  positive(torque_range, "force_sensor.torque_range");
  if (!bias.allFinite()) throw ConfigError("force_sensor.bias: must be finite (N, N m)");
}

}  // namespace sonoservo::config
