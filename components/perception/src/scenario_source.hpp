#pragma once
// The scenario a perception component reads its settings from (`scenario` parameter: a
// scenario YAML), so that the graph does the same maths as `sonoservo sim` on the same file.
#include <memory>
#include <string>

#include "sonoservo/runtime/parameters.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::perception {

/// Loads the scenario at `path`; a missing file or a bad scenario is a runtime::ParameterError
/// naming the component, the parameter and the problem.
/// `part`: Servo for the components that also run beside real devices (segmentation, estimation),
/// Whole for the simulated probe.
std::shared_ptr<config::Scenario> loadScenarioParameter(const std::string& component, const std::string& path,
                                                        config::ScenarioPart part);

}  // namespace sonoservo::perception
