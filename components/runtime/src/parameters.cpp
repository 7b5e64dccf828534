#include <sonoservo/runtime/parameters.hpp>

namespace sonoservo::runtime {

Parameters::Parameters(std::string componentName, YAML::Node values)
    : componentName_(std::move(componentName)), values_(values ? values : YAML::Node(YAML::NodeType::Map)) {
  if (values_.IsNull()) values_ = YAML::Node(YAML::NodeType::Map);
  if (!values_.IsMap())
    throw ParameterError("component '" + componentName_ + "': parameters must be a map of name: value");
}

void Parameters::rejectUndeclared() const {
  std::string unknown;
  for (const auto& entry : values_) {
    const auto key = entry.first.as<std::string>();
    if (!declared_.count(key)) unknown += (unknown.empty() ? "'" : ", '") + key + "'";
  }
  if (!unknown.empty()) throw ParameterError("component '" + componentName_ + "': unknown parameter(s) " + unknown);
}

void Parameters::fail(const std::string& name, const std::string& problem) const {
  throw ParameterError("component '" + componentName_ + "': parameter '" + name + "' " + problem);
}

namespace check {
ParameterCheck<std::string> oneOf(std::vector<std::string> allowed) {
  return [allowed = std::move(allowed)](const std::string& v) -> std::optional<std::string> {
    for (const auto& a : allowed)
      if (v == a) return std::nullopt;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    return "must be one of " + list + " (got '" + v + "')";
  };
}
ParameterCheck<std::string> notEmpty() {
  return [](const std::string& v) -> std::optional<std::string> {
    if (!v.empty()) return std::nullopt;
    return "must not be empty";
  };
}
}  // namespace check

}  // namespace sonoservo::runtime
