#pragma once
// A container: one process-level DDS participant (Fast DDS or Cyclone DDS, chosen at run time)
// hosting any set of registered components, each on its own executor thread. Components of one
// container exchange messages in-process (shared pointers, no serialisation); DDS carries them to
// other containers, whatever vendor those use.
#include <sonoservo/runtime/component.hpp>
#include <sonoservo/runtime/intra_process_bus.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

namespace sonoservo::runtime {

struct ContainerOptions {
  std::string name = "container";
  TransportOptions transport;
};

struct ComponentSpec {
  std::string type;       ///< registered type name, e.g. "servo"
  std::string name;       ///< instance name (defaults to the type)
  YAML::Node parameters;  ///< map of parameter name -> value
  bool realtime = false;  ///< ask for SCHED_FIFO on the component's executor (the command streamer)
  YAML::Node faults{};    ///< fault injection (test aid, fault_injection.hpp); null: none
};

class Container {
 public:
  explicit Container(ContainerOptions options);
  ~Container();  ///< shuts every component down (reverse load order), then the participant

  /// Constructs a component (Unconfigured). ParameterError / std::invalid_argument name the problem.
  Component& load(const ComponentSpec& spec);

  // Lifecycle of all components, in load order (shutdown in reverse). Errors name the component.
  void configureAll();
  void activateAll();
  void deactivateAll();
  void shutdownAll();

  Component& component(const std::string& name);
  std::vector<std::string> componentNames() const;
  Transport& transport() { return *transport_; }
  const ContainerOptions& options() const { return options_; }

 private:
  struct Loaded {
    std::unique_ptr<ComponentContext> context;
    std::unique_ptr<Component> component;
  };
  void transition(Loaded& loaded, void (Component::*step)());

  ContainerOptions options_;
  std::unique_ptr<Transport> transport_;
  IntraProcessBus bus_;
  std::vector<Loaded> components_;
};

}  // namespace sonoservo::runtime
