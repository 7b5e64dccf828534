#include <sonoservo/runtime/container.hpp>
#include <sonoservo/runtime/component_registry.hpp>
#include <sonoservo/runtime/logger.hpp>
#include <sonoservo/runtime/steady_allocator.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace sonoservo::runtime {

Container::Container(ContainerOptions options) : options_(std::move(options)) {
  // A container is a component process: its frame-rate buffers must not page-fault every frame.
  if (!useSteadyAllocator())
    runtimeLogger().warn("container " + options_.name + ": glibc refused the malloc thresholds");
  transport_ = makeTransport(options_.transport);
}

Container::~Container() {
  try {
    shutdownAll();
  } catch (...) {
    // Destructors must not throw; shutdownAll() already reported per component.
  }
  // Stop callbacks and readers before destroying components, then components before the transport.
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) it->context->close();
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) it->component.reset();
  components_.clear();
  transport_.reset();
}

Component& Container::load(const ComponentSpec& spec) {
  const std::string name = spec.name.empty() ? spec.type : spec.name;
  if (std::any_of(components_.begin(), components_.end(), [&](const Loaded& l) { return l.component->name() == name; }))
    throw std::invalid_argument("container '" + options_.name + "': component name '" + name + "' is used twice");
  Loaded loaded;
  FaultPlan faults = faultPlanFromYaml(spec.faults, "component '" + name + "': faults");
  if (!faults.empty())
    runtimeLogger().warn("container " + options_.name + ": component '" + name + "' runs with injected faults");
  loaded.context = std::make_unique<ComponentContext>(name, *transport_, bus_, spec.realtime, std::move(faults));
  Parameters parameters(name, spec.parameters);
  loaded.component =
      ComponentRegistry::instance().create(spec.type, ComponentOptions{name, parameters, *loaded.context});
  parameters.rejectUndeclared();  // a typo in a launch file is an error, not a silent default
  components_.push_back(std::move(loaded));
  return *components_.back().component;
}

void Container::transition(Loaded& loaded, void (Component::*step)()) {
  // On the component's executor: hooks never race with the component's own callbacks.
  loaded.context->executor().runSync([&] { (loaded.component.get()->*step)(); });
}

void Container::configureAll() {
  for (auto& loaded : components_) transition(loaded, &Component::configure);
}

void Container::activateAll() {
  for (auto& loaded : components_) transition(loaded, &Component::activate);
}

void Container::deactivateAll() {
  for (auto it = components_.rbegin(); it != components_.rend(); ++it)
    if (it->component->state() == LifecycleState::Active) transition(*it, &Component::deactivate);
}

void Container::shutdownAll() {
  std::string failures;
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) {
    try {
      transition(*it, &Component::shutdown);
    } catch (const std::exception& error) {
      failures += "\n  " + it->component->name() + ": " + error.what();
    }
  }
  if (!failures.empty()) throw std::runtime_error("container '" + options_.name + "': shutdown failed:" + failures);
}

Component& Container::component(const std::string& name) {
  for (auto& loaded : components_)
    if (loaded.component->name() == name) return *loaded.component;
  throw std::invalid_argument("container '" + options_.name + "' has no component '" + name + "'");
}

std::vector<std::string> Container::componentNames() const {
  std::vector<std::string> names;
  for (const auto& loaded : components_) names.push_back(loaded.component->name());
  return names;
}

}  // namespace sonoservo::runtime
