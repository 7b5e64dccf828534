#pragma once
// Strict reading of YAML maps for user-facing files: every unknown key and every missing
// required key is an error that names the key by its full path (e.g. "control.gain"). Used only
// inside the configuration parsers: no YAML node leaves this library.
#include <yaml-cpp/yaml.h>

#include <array>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "sonoservo/config/config_error.hpp"

namespace sonoservo::config {

class YamlFields {
 public:
  /// `path` names the map for messages ("" for the document root). Throws if node is not a map.
  YamlFields(const YAML::Node& node, std::string path);

  /// Throws ConfigError for any key not in `allowed`.
  void allowOnly(std::initializer_list<const char*> allowed) const;
  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key) const;  ///< required
  std::string keyPath(const std::string& key) const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key) const;
  int integer(const std::string& key, int fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key, std::size_t expected_size) const;
  std::vector<std::string> texts(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string path_;
};

/// A 6-vector [x, y, z, tux, tuy, tuz] (or a twist) from a YAML sequence; names `path` on error.
std::array<double, 6> sixVector(const YAML::Node& node, const std::string& path);

}  // namespace sonoservo::config
