#include "sonoservo/pipeline/target_capture.hpp"

#include <stdexcept>

#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::pipeline {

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

}  // namespace sonoservo::pipeline
