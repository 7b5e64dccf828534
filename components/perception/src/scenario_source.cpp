#include "scenario_source.hpp"

#include <filesystem>

namespace sonoservo::perception {

std::shared_ptr<config::Scenario> loadScenarioParameter(const std::string& component, const std::string& path,
                                                        config::ScenarioPart part) {
  const std::string where = "component '" + component + "': parameter 'scenario': ";
  if (!std::filesystem::exists(path)) throw runtime::ParameterError(where + "no such file '" + path + "'");
  try {
    return std::make_shared<config::Scenario>(config::loadScenarioFile(path, part));
  } catch (const std::exception& e) {
    throw runtime::ParameterError(where + "'" + path + "': " + e.what());
  }
}

}  // namespace sonoservo::perception
