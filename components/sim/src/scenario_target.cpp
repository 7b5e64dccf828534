#include "sonoservo/sim/scenario_target.hpp"

#include <stdexcept>

#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/sim/perception.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::sim {

ScenarioTarget captureScenarioTarget(const Scenario& scenario, int index, SectionSensor* sensor) {
  const TargetSpec& target = scenario.targets.at(index);
  const FeatureSet set = scenario.featureSet();
  const bool from_image = scenario.capture == "image";
  ScenarioTarget out;
  std::optional<pipeline::CapturedTarget> exact;
  if (scenario.hasPhantom()) {
    phantom::SliceOptions options;
    options.points = scenario.contour_points;
    std::vector<Contour> sections;
    try {
      sections = phantom::slice(scenario.phantom, target.pose, options);
    } catch (const phantom::NoSection&) {
      if (!from_image) throw;
    }
    if (!from_image) {
      exact = pipeline::targetFromSections(std::move(sections), set, "the target pose");
    } else if (static_cast<int>(sections.size()) >= set.sections()) {
      try {  // with `capture: image` an exact s* that cannot be had is only not reported
        exact = pipeline::targetFromSections(std::move(sections), set, "the target pose");
      } catch (const std::exception&) {
      }
    }
  }
  if (exact) out.exact_s_star = exact->s_star;
  if (!from_image) {
    if (!exact) throw std::runtime_error("capture: exact needs the scenario's phantom");
    out.desired = std::move(*exact);
    return out;
  }
  if (!sensor) throw std::runtime_error("capture: image needs the scenario's imaging sensor");
  out.desired = pipeline::targetFromSections(sensor->capture(target.pose, target.seed_point), set, "the target image");
  return out;
}

}  // namespace sonoservo::sim
