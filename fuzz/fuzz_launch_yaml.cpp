// Launch YAML (bringup/*.launch.yaml) -> LaunchFile, with the graph's component types known.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "sonoservo/launch/launch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;
  }
  static const std::vector<std::string> known = {"sim_robot", "imaging",          "segmentation", "estimation",
                                                 "servo",     "command_streamer", "mission"};
  try {
    const auto launch = sonoservo::launch::parseLaunchFile(root, "/nonexistent-fuzz-dir/fuzz.launch.yaml", {}, known);
    volatile std::size_t n = launch.containers.size();
    (void)n;
  } catch (const sonoservo::launch::LaunchError&) {
  } catch (const YAML::Exception&) {
  }
  return 0;
}
