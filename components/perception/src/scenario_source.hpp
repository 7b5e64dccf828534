#pragma once
// The scenario a perception component reads its settings from (`scenario` parameter: a sim
// scenario YAML), so that the graph does the same maths as `sonoservo sim` on the same file.
#include <memory>
#include <string>

#include "sonoservo/runtime/parameters.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::perception {

/// Loads the scenario at `path`; a missing file or a bad scenario is a runtime::ParameterError
/// naming the component, the parameter and the problem.
std::shared_ptr<sim::Scenario> loadScenarioParameter(const std::string& component, const std::string& path);

}  // namespace sonoservo::perception
