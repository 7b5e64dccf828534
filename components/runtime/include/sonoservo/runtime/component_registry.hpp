#pragma once
// Process-wide table of component types by name, filled by SONOSERVO_REGISTER_COMPONENT at static
// initialisation. Link component libraries so their registrations are kept: as SHARED libraries, or
// static ones with $<LINK_LIBRARY:WHOLE_ARCHIVE,lib> (an unreferenced object file is otherwise dropped).
#include <sonoservo/runtime/component.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sonoservo::runtime {

using ComponentFactory = std::function<std::unique_ptr<Component>(const ComponentOptions&)>;

class ComponentRegistry {
 public:
  static ComponentRegistry& instance();
  /// Throws std::logic_error if the name is taken (two classes registered as the same component).
  bool add(const std::string& typeName, ComponentFactory factory);
  bool contains(const std::string& typeName) const;
  /// Throws std::invalid_argument naming the type and listing the registered ones.
  std::unique_ptr<Component> create(const std::string& typeName, const ComponentOptions& options) const;
  std::vector<std::string> typeNames() const;

 private:
  std::map<std::string, ComponentFactory> factories_;
};

}  // namespace sonoservo::runtime

#define SONOSERVO_REGISTRATION_CONCAT_INNER(a, b) a##b
#define SONOSERVO_REGISTRATION_CONCAT(a, b) SONOSERVO_REGISTRATION_CONCAT_INNER(a, b)
/// Registers ClassName (constructible from const ComponentOptions&) as component type `typeName`.
#define SONOSERVO_REGISTER_COMPONENT(ClassName, typeName)                                                 \
  namespace {                                                                                             \
  [[maybe_unused]] const bool SONOSERVO_REGISTRATION_CONCAT(sonoservoComponentRegistered_, __COUNTER__) = \
      ::sonoservo::runtime::ComponentRegistry::instance().add(                                            \
          typeName, [](const ::sonoservo::runtime::ComponentOptions& options) {                           \
            return std::unique_ptr<::sonoservo::runtime::Component>(new ClassName(options));              \
          });                                                                                             \
  }
