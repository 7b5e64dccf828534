#include "sonoservo/launch/launch_file.hpp"

#include <algorithm>
#include <set>

namespace sonoservo::launch {
namespace {

void allowOnly(const YAML::Node& map, const std::string& where, std::initializer_list<const char*> allowed) {
  if (!map.IsMap()) throw LaunchError(where + ": expected a map");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw LaunchError((where.empty() ? "" : where + ".") + key + ": unknown key (allowed here: " + list + ")");
    }
  }
}

std::string path(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

template <class T>
T scalar(const YAML::Node& node, const std::string& where, const char* what) {
  if (!node.IsScalar()) throw LaunchError(where + ": expected " + what);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw LaunchError(where + ": expected " + what + " (got '" + node.as<std::string>() + "')");
  }
}

std::string requiredText(const YAML::Node& map, const std::string& where, const std::string& key) {
  if (!map[key]) throw LaunchError(path(where, key) + ": missing (required)");
  const auto text = scalar<std::string>(map[key], path(where, key), "a string");
  if (text.empty()) throw LaunchError(path(where, key) + ": must not be empty");
  return text;
}

YAML::Node substituteAll(const YAML::Node& node, const LaunchFile& launch, const std::string& where) {
  if (node.IsScalar()) {
    const std::string text = node.Scalar();
    if (text.find("$(") == std::string::npos) return YAML::Clone(node);
    return YAML::Node(substitute(text, launch, where));
  }
  if (node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < node.size(); ++i)
      out.push_back(substituteAll(node[i], launch, where + "[" + std::to_string(i) + "]"));
    return out;
  }
  if (node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& kv : node)
      out[kv.first.as<std::string>()] = substituteAll(kv.second, launch, where + "." + kv.first.as<std::string>());
    return out;
  }
  return YAML::Clone(node);
}

ComponentEntry parseComponent(const YAML::Node& node, const std::string& where, const LaunchFile& launch,
                              const std::vector<std::string>& knownTypes) {
  allowOnly(node, where, {"type", "name", "parameters", "realtime", "faults"});
  ComponentEntry c;
  c.type = requiredText(node, where, "type");
  if (!knownTypes.empty() && std::find(knownTypes.begin(), knownTypes.end(), c.type) == knownTypes.end()) {
    std::string list;
    for (const auto& t : knownTypes) list += (list.empty() ? "" : ", ") + t;
    throw LaunchError(path(where, "type") + ": unknown component type '" + c.type + "' (known: " + list + ")");
  }
  c.name = node["name"] ? requiredText(node, where, "name") : c.type;
  if (node["realtime"]) c.realtime = scalar<bool>(node["realtime"], path(where, "realtime"), "true or false");
  if (node["parameters"] && !node["parameters"].IsNull()) {
    if (!node["parameters"].IsMap()) throw LaunchError(path(where, "parameters") + ": expected a map");
    c.parameters = substituteAll(node["parameters"], launch, path(where, "parameters"));
  }
  if (node["faults"] && !node["faults"].IsNull()) {
    if (!node["faults"].IsMap()) throw LaunchError(path(where, "faults") + ": expected a map");
    c.faults = YAML::Clone(node["faults"]);
  }
  return c;
}

void checkVendor(const std::string& vendor, const std::string& where) {
  if (vendor != "fastdds" && vendor != "cyclonedds")
    throw LaunchError(where + ": unknown vendor '" + vendor + "' (fastdds or cyclonedds)");
}

}  // namespace

bool ContainerEntry::has(const std::string& type) const {
  return std::any_of(components.begin(), components.end(), [&](const ComponentEntry& c) { return c.type == type; });
}

const ContainerEntry& LaunchFile::container(const std::string& name) const {
  for (const auto& c : containers)
    if (c.name == name) return c;
  std::string list;
  for (const auto& c : containers) list += (list.empty() ? "" : ", ") + c.name;
  throw LaunchError(file.string() + ": no container '" + name + "' (containers: " + list + ")");
}

std::string substitute(const std::string& text, const LaunchFile& launch, const std::string& where) {
  std::string out;
  std::size_t at = 0;
  for (;;) {
    const auto open = text.find("$(", at);
    if (open == std::string::npos) break;
    const auto close = text.find(')', open);
    if (close == std::string::npos) throw LaunchError(where + ": unterminated substitution in '" + text + "'");
    out += text.substr(at, open - at);
    const std::string name = text.substr(open + 2, close - open - 2);
    if (name == "scenario")
      out += launch.scenario.string();
    else if (name == "domain")
      out += std::to_string(launch.domain);
    else if (name == "launch_dir")
      out += launch.file.parent_path().string();
    else
      throw LaunchError(where + ": unknown substitution $(" + name +
                        ") (known: $(scenario), $(domain), $(launch_dir))");
    at = close + 1;
  }
  return out + text.substr(at);
}

LaunchFile parseLaunchFile(const YAML::Node& root, const std::filesystem::path& file, const LaunchOverrides& overrides,
                           const std::vector<std::string>& knownTypes) {
  if (!root || !root.IsMap())
    throw LaunchError(file.string() + ": a launch file is a map (scenario, domain, containers)");
  allowOnly(root, "", {"scenario", "domain", "mission", "containers"});
  LaunchFile launch;
  launch.file = std::filesystem::absolute(file).lexically_normal();
  if (overrides.scenario) {
    launch.scenario = std::filesystem::absolute(*overrides.scenario).lexically_normal();
  } else {
    const std::filesystem::path given = requiredText(root, "", "scenario");
    launch.scenario = (given.is_absolute() ? given : launch.file.parent_path() / given).lexically_normal();
  }
  // The error_code overload: a path the OS refuses (a name too long, ...) is "no file", not a
  // filesystem_error escaping the parser (found by fuzz_launch_yaml).
  std::error_code error;
  if (!std::filesystem::exists(launch.scenario, error))
    throw LaunchError("scenario: no file '" + launch.scenario.string() + "'" +
                      (error ? " (" + error.message() + ")" : ""));
  launch.domain = root["domain"] ? scalar<int>(root["domain"], "domain", "an integer") : 0;
  if (overrides.domain) launch.domain = *overrides.domain;
  if (launch.domain < 0 || launch.domain > 232)
    throw LaunchError("domain: must be in [0, 232] (got " + std::to_string(launch.domain) + ")");
  if (const auto m = root["mission"]) {
    allowOnly(m, "mission", {"vendor", "timeout", "capture"});
    if (m["capture"]) launch.mission.capture = requiredText(m, "mission", "capture");
    if (launch.mission.capture != "graph" && launch.mission.capture != "scenario")
      throw LaunchError("mission.capture: unknown value '" + launch.mission.capture + "' (graph or scenario)");
    if (m["vendor"]) launch.mission.vendor = requiredText(m, "mission", "vendor");
    checkVendor(launch.mission.vendor, "mission.vendor");
    if (m["timeout"]) {
      launch.mission.timeout = scalar<double>(m["timeout"], "mission.timeout", "a number (s)");
      if (!(*launch.mission.timeout > 0)) throw LaunchError("mission.timeout: must be > 0");
    }
  }
  const YAML::Node containers = root["containers"];
  if (!containers) throw LaunchError("containers: missing (required)");
  if (!containers.IsSequence() || containers.size() == 0) throw LaunchError("containers: expected a non-empty list");
  std::set<std::string> containerNames, componentNames;
  for (std::size_t i = 0; i < containers.size(); ++i) {
    const std::string where = "containers[" + std::to_string(i) + "]";
    allowOnly(containers[i], where,
              {"name", "vendor", "components", "interface", "peers", "respawn", "respawn_delay", "respawn_max"});
    ContainerEntry c;
    c.name = requiredText(containers[i], where, "name");
    if (!containerNames.insert(c.name).second)
      throw LaunchError(path(where, "name") + ": container '" + c.name + "' is named twice");
    c.vendor = requiredText(containers[i], where, "vendor");
    checkVendor(c.vendor, path(where, "vendor"));
    if (containers[i]["interface"]) c.interfaceAddress = requiredText(containers[i], where, "interface");
    if (const auto peers = containers[i]["peers"]) {
      if (!peers.IsSequence()) throw LaunchError(path(where, "peers") + ": expected a list of IPv4 addresses");
      for (std::size_t k = 0; k < peers.size(); ++k)
        c.peers.push_back(
            scalar<std::string>(peers[k], path(where, "peers") + "[" + std::to_string(k) + "]", "an IPv4 address"));
    }
    if (containers[i]["respawn"])
      c.respawn = scalar<bool>(containers[i]["respawn"], path(where, "respawn"), "true or false");
    if (containers[i]["respawn_delay"]) {
      c.respawn_delay = scalar<double>(containers[i]["respawn_delay"], path(where, "respawn_delay"), "a number (s)");
      if (!(c.respawn_delay >= 0 && c.respawn_delay <= 60))
        throw LaunchError(path(where, "respawn_delay") + ": must be in [0, 60] s");
    }
    if (containers[i]["respawn_max"]) {
      c.respawn_max = scalar<int>(containers[i]["respawn_max"], path(where, "respawn_max"), "an integer");
      if (c.respawn_max < 1 || c.respawn_max > 100)
        throw LaunchError(path(where, "respawn_max") + ": must be in [1, 100]");
    }
    const YAML::Node list = containers[i]["components"];
    if (!list || !list.IsSequence() || list.size() == 0)
      throw LaunchError(path(where, "components") + ": expected a non-empty list");
    for (std::size_t k = 0; k < list.size(); ++k) {
      auto entry = parseComponent(list[k], where + ".components[" + std::to_string(k) + "]", launch, knownTypes);
      // Names are unique graph-wide: they name nodes and their log lines.
      if (!componentNames.insert(entry.name).second)
        throw LaunchError(where + ".components[" + std::to_string(k) + "].name: component '" + entry.name +
                          "' is named twice");
      c.components.push_back(std::move(entry));
    }
    launch.containers.push_back(std::move(c));
  }
  return launch;
}

LaunchFile loadLaunchFile(const std::filesystem::path& file, const LaunchOverrides& overrides,
                          const std::vector<std::string>& knownTypes) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw LaunchError("cannot read launch file '" + file.string() + "'");
  } catch (const YAML::Exception& e) {
    throw LaunchError(file.string() + ": " + e.what());
  }
  return parseLaunchFile(root, file, overrides, knownTypes);
}

}  // namespace sonoservo::launch
