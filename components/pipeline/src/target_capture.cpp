#include "sonoservo/control/target_capture.hpp"

#include <stdexcept>

#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::control {

CapturedTarget targetFromSections(std::vector<Contour> sections, const FeatureSet& features,
                                  const std::string& source) {
  if (static_cast<int>(sections.size()) < features.sections())
    throw std::runtime_error(source + " shows " + std::to_string(sections.size()) + " section(s), " +
                             std::to_string(features.sections()) + " needed");
  sections.resize(features.sections());
  std::vector<SectionFeatures> values;
  // s* from the points only (the simulated loop does the same): normals do not change s.
  for (const auto& c : sections) values.push_back(computeSectionFeatures(Contour{c.points, {}}));
  return CapturedTarget{features.value(values), std::move(sections)};
}

CapturedTarget captureTarget(const phantom::Phantom& phantom, const Pose& world_T_probe, const FeatureSet& features,
                             int contour_points) {
  phantom::SliceOptions options;
  options.points = contour_points;
  return targetFromSections(phantom::slice(phantom, world_T_probe, options), features, "the target pose");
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
  return targetFromSections(sensor->capture(target.pose, target.seed_point), set, "the target image");
}

}  // namespace sonoservo::control
