#pragma once
// The one error of the configuration layer: a scenario, servo or world setting that cannot be
// used. The message names the key by its full path ("control.gain: must be positive").
#include <stdexcept>

namespace sonoservo::config {

class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace sonoservo::config
