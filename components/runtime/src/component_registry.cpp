#include <sonoservo/runtime/component_registry.hpp>

#include <stdexcept>

namespace sonoservo::runtime {

ComponentRegistry& ComponentRegistry::instance() {
  static ComponentRegistry registry;  // constructed on first use: safe from any static initialiser
  return registry;
}

bool ComponentRegistry::add(const std::string& typeName, ComponentFactory factory) {
  if (typeName.empty() || !factory) throw std::logic_error("component registration needs a name and a factory");
  if (!factories_.emplace(typeName, std::move(factory)).second)
    throw std::logic_error("component type '" + typeName + "' is registered twice");
  return true;
}

bool ComponentRegistry::contains(const std::string& typeName) const { return factories_.count(typeName) > 0; }

std::unique_ptr<Component> ComponentRegistry::create(const std::string& typeName,
                                                     const ComponentOptions& options) const {
  auto found = factories_.find(typeName);
  if (found == factories_.end()) {
    std::string known;
    for (const auto& [name, factory] : factories_) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("unknown component type '" + typeName +
                                "' (registered: " + (known.empty() ? std::string("none") : known) + ")");
  }
  return found->second(options);
}

std::vector<std::string> ComponentRegistry::typeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories_) names.push_back(name);
  return names;
}

}  // namespace sonoservo::runtime
