#include "sonoservo/control/target_capture.hpp"

#include <stdexcept>

#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::control {

CapturedTarget captureTarget(const phantom::Phantom& phantom, const Pose& world_T_probe, const FeatureSet& features,
                             int contour_points) {
  phantom::SliceOptions options;
  options.points = contour_points;
  auto sections = phantom::slice(phantom, world_T_probe, options);
  if (static_cast<int>(sections.size()) < features.sections())
    throw std::runtime_error("the target pose shows " + std::to_string(sections.size()) + " section(s), " +
                             std::to_string(features.sections()) + " needed");
  sections.resize(features.sections());
  std::vector<SectionFeatures> values;
  // s* from the points only (the simulated loop does the same): normals do not change s.
  for (const auto& c : sections) values.push_back(computeSectionFeatures(Contour{c.points, {}}));
  return CapturedTarget{features.value(values), sections};
}

}  // namespace sonoservo::control

#include "sonoservo/sim/perception.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::control {

CapturedTarget captureScenarioTarget(const sim::Scenario& scenario, int index, sim::SectionSensor* sensor) {
  const auto& target = scenario.targets.at(index);
  const FeatureSet set = scenario.featureSet();
  if (scenario.capture != "image") return captureTarget(scenario.phantom, target.pose, set, scenario.contour_points);
  if (!sensor) throw std::runtime_error("capture: image needs the scenario's imaging sensor");
  auto sections = sensor->capture(target.pose, target.seed_point);
  if (static_cast<int>(sections.size()) < set.sections())
    throw std::runtime_error("the target image shows " + std::to_string(sections.size()) + " section(s), " +
                             std::to_string(set.sections()) + " needed");
  sections.resize(set.sections());
  std::vector<SectionFeatures> values;
  for (const auto& c : sections) values.push_back(computeSectionFeatures(Contour{c.points, {}}));
  return CapturedTarget{set.value(values), sections};
}

}  // namespace sonoservo::control
