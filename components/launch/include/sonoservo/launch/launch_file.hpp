#pragma once
// Launch files (bringup/*.launch.yaml): which containers run, on which DDS vendor, with which
// components and parameters. DDS-free: parsing, substitutions and strict validation only.
//
//   scenario: scenarios/ellipsoid_model_l1.yaml   # relative to the launch file; --scenario replaces it
//   domain: 0                                     # DDS domain, 0..232; --domain replaces it
//   mission: {vendor: fastdds, timeout: 120, capture: graph}  # optional: the launcher's participant,
//                                                 # s, s* source (graph | scenario)
//   containers:
//     - name: control
//       vendor: cyclonedds                        # fastdds | cyclonedds
//       interface: 127.0.0.1                      # optional, multi-host: this host's address
//       peers: [10.0.0.2]                         # optional, multi-host: the other hosts
//       respawn: false                            # optional: restart the process when it dies
//       respawn_delay: 0.5                        # s before a restart; respawn_max: 3 restarts
//       components:
//         - {type: servo, name: servo, parameters: {scenario: $(scenario)}, realtime: false}
//
// Substitutions in parameter strings: $(scenario) (absolute path of the scenario in use),
// $(domain), $(launch_dir) (folder of the launch file). Anything else in $(...) is an error.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sonoservo::launch {

class LaunchError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ComponentEntry {
  std::string type;
  std::string name;       ///< defaults to the type
  YAML::Node parameters;  ///< map, substitutions applied
  bool realtime = false;
  YAML::Node faults{};  ///< `faults:` test aid (runtime/fault_injection.hpp), validated by the container
};

struct ContainerEntry {
  std::string name;
  std::string vendor;  ///< "fastdds" | "cyclonedds"
  std::vector<ComponentEntry> components;
  std::optional<std::string> interfaceAddress;  ///< `interface:` IPv4 of the DDS interface (default 127.0.0.1)
  std::vector<std::string> peers;               ///< `peers:` hosts of other containers (multi-host)
  bool respawn = false;        ///< `respawn:` the launcher restarts the process when it dies (as ROS 2 launch)
  double respawn_delay = 0.5;  ///< s before a restart
  int respawn_max = 3;         ///< restarts before a death ends the run
  bool has(const std::string& type) const;
};

struct MissionEntry {
  std::string vendor = "fastdds";
  std::optional<double> timeout;  ///< s; default: from the scenario's frame budget
  /// s*: "graph" (the image the graph's probe acquires at the target pose, segmented by the graph's
  /// segmentation; default) or "scenario" (the scenario's capture rule, as `sonoservo sim`).
  std::string capture = "graph";
};

struct LaunchFile {
  std::filesystem::path file;      ///< absolute
  std::filesystem::path scenario;  ///< absolute
  int domain = 0;
  MissionEntry mission;
  std::vector<ContainerEntry> containers;
  /// Throws LaunchError listing the containers when there is none of that name.
  const ContainerEntry& container(const std::string& name) const;
};

struct LaunchOverrides {
  std::optional<std::filesystem::path> scenario;  ///< relative to the working directory
  std::optional<int> domain;
};

/// `knownTypes`: the registered component types (an unknown type is an error naming the known ones);
/// empty skips that check. Throws LaunchError with the key path (e.g. "containers[1].vendor").
LaunchFile parseLaunchFile(const YAML::Node& root, const std::filesystem::path& file, const LaunchOverrides& overrides,
                           const std::vector<std::string>& knownTypes);
LaunchFile loadLaunchFile(const std::filesystem::path& file, const LaunchOverrides& overrides,
                          const std::vector<std::string>& knownTypes);

/// Applies $(scenario), $(domain), $(launch_dir) to one string; throws LaunchError for others.
std::string substitute(const std::string& text, const LaunchFile& launch, const std::string& where);

}  // namespace sonoservo::launch
