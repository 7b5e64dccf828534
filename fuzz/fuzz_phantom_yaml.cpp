// Phantom YAML (bringup/phantoms/*.yaml, the `phantom:` of a scenario) -> Phantom, then one slice
// query on it. yaml-cpp's own parse errors are not what is fuzzed: they end the input early.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "sonoservo/phantom/phantom.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;
  }
  try {
    const sonoservo::phantom::Phantom phantom = sonoservo::phantom::phantomFromYaml(root);
    volatile double r = phantom.boundingRadius();
    (void)r;
  } catch (const sonoservo::phantom::InvalidPhantom&) {
  } catch (const YAML::Exception&) {  // a typed read of a node (as<double>() of a map, ...)
  }
  return 0;
}
