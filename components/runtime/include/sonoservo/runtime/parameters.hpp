#pragma once
// Typed component parameters with defaults and validation. A component declares each parameter in
// its constructor; a bad value (wrong type, failed check) or a parameter nobody declared (a typo in
// the launch file) is a ParameterError at start-up that names the component and the parameter.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sonoservo::runtime {

class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Returns an error message for a bad value, or nothing when the value is acceptable.
template <class T>
using ParameterCheck = std::function<std::optional<std::string>(const T&)>;

class Parameters {
 public:
  /// `values` is a YAML map (or null for "no parameters"); throws ParameterError otherwise.
  Parameters(std::string componentName, YAML::Node values);

  /// Value of `name` (or `fallback` if not given), converted to T and checked. Doubles must be finite.
  /// T: bool, int, double, std::string, std::vector<double>, std::vector<std::string>.
  template <class T>
  T declare(const std::string& name, const T& fallback, const ParameterCheck<T>& check = {}) {
    declared_.insert(name);
    const YAML::Node node = values_[name];
    T value = node ? convert<T>(name, node) : fallback;
    if constexpr (std::is_same_v<T, double>)
      if (!std::isfinite(value)) fail(name, "must be a finite number");
    if (check)
      if (auto problem = check(value)) fail(name, *problem);
    return value;
  }

  /// Like declare(), for a parameter whose default is only known later (from a file read in
  /// onConfigure): the checked value when given, nothing otherwise.
  template <class T>
  std::optional<T> declareOptional(const std::string& name, const ParameterCheck<T>& check = {}) {
    declared_.insert(name);
    const YAML::Node node = values_[name];
    if (!node) return std::nullopt;
    return declare<T>(name, T{}, check);
  }

  /// Throws ParameterError listing given parameters that no declare() asked for.
  void rejectUndeclared() const;
  const std::string& componentName() const { return componentName_; }

 private:
  template <class T>
  T convert(const std::string& name, const YAML::Node& node) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(name, "has the wrong type (got '" + YAML::Dump(node) + "')");
    }
  }
  [[noreturn]] void fail(const std::string& name, const std::string& problem) const;

  std::string componentName_;
  YAML::Node values_;
  std::set<std::string> declared_;
};

namespace check {
template <class T>
ParameterCheck<T> positive() {
  return [](const T& v) -> std::optional<std::string> {
    if (v > T{}) return std::nullopt;
    return "must be > 0";
  };
}
template <class T>
ParameterCheck<T> inRange(T low, T high) {
  return [=](const T& v) -> std::optional<std::string> {
    if (v >= low && v <= high) return std::nullopt;
    return "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  };
}
ParameterCheck<std::string> oneOf(std::vector<std::string> allowed);
ParameterCheck<std::string> notEmpty();
}  // namespace check

}  // namespace sonoservo::runtime
