#include "yaml_fields.hpp"

#include <algorithm>
#include <cmath>

namespace sonoservo::config {
namespace {

double toNumber(const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) throw ConfigError(path + ": expected a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(path + ": '" + n.Scalar() + "' is not a number");
  }
  if (!std::isfinite(v)) throw ConfigError(path + ": must be finite");
  return v;
}

}  // namespace

YamlFields::YamlFields(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
  if (!node_.IsMap()) throw ConfigError((path_.empty() ? std::string("document") : path_) + ": expected a map of keys");
}

std::string YamlFields::keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void YamlFields::allowOnly(std::initializer_list<const char*> allowed) const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw ConfigError(keyPath(key) + ": unknown key (allowed here: " + list + ")");
    }
  }
}

bool YamlFields::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlFields::node(const std::string& key) const {
  if (!has(key)) throw ConfigError(keyPath(key) + ": missing required key");
  return node_[key];
}

double YamlFields::number(const std::string& key) const { return toNumber(node(key), keyPath(key)); }
double YamlFields::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

int YamlFields::integer(const std::string& key) const {
  const double v = number(key);
  if (v != std::floor(v) || std::abs(v) > 2e9) throw ConfigError(keyPath(key) + ": expected an integer");
  return static_cast<int>(v);
}
int YamlFields::integer(const std::string& key, int fallback) const { return has(key) ? integer(key) : fallback; }

std::string YamlFields::text(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsScalar()) throw ConfigError(keyPath(key) + ": expected a string");
  return n.Scalar();
}
std::string YamlFields::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::vector<double> YamlFields::numbers(const std::string& key, std::size_t expected_size) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence() || n.size() != expected_size)
    throw ConfigError(keyPath(key) + ": expected a list of " + std::to_string(expected_size) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(toNumber(n[i], keyPath(key) + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::string> YamlFields::texts(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence()) throw ConfigError(keyPath(key) + ": expected a list");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) throw ConfigError(keyPath(key) + "[" + std::to_string(i) + "]: expected a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::array<double, 6> sixVector(const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence() || n.size() != 6)
    throw ConfigError(path + ": expected a list of 6 numbers [x, y, z, tux, tuy, tuz]");
  std::array<double, 6> out{};
  for (std::size_t i = 0; i < 6; ++i) out[i] = toNumber(n[i], path + "[" + std::to_string(i) + "]");
  return out;
}

}  // namespace sonoservo::config
