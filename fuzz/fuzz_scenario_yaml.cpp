// Scenario YAML (bringup/scenarios/*.yaml) -> validated Scenario and its feature set.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "sonoservo/phantom/phantom.hpp"
#include "sonoservo/config/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;
  }
  try {
    const sonoservo::config::Scenario scenario = sonoservo::config::scenarioFromYaml(root, "fuzz");
    volatile int rows = scenario.servo.featureSet().rows();
    (void)rows;
  } catch (const sonoservo::config::ConfigError&) {
  } catch (const sonoservo::phantom::InvalidPhantom&) {
  } catch (const YAML::Exception&) {
  } catch (const std::invalid_argument&) {  // FeatureSet::fromNames
  }
  return 0;
}
