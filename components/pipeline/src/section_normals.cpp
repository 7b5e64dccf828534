#include "sonoservo/pipeline/section_normals.hpp"

#include <stdexcept>

namespace sonoservo::pipeline {

SectionNormals::SectionNormals(estimation::ModelFreeConfig config, int max_sections)
    : config_(std::move(config)), max_sections_(max_sections) {
  config_.validate();
  if (max_sections_ < 1) throw std::invalid_argument("section normals: max_sections must be >= 1");
}

SectionEstimate SectionNormals::update(std::uint32_t id, const Contour& contour, const Pose& world_T_probe) {
  SectionEstimate out;
  if (id >= static_cast<std::uint32_t>(max_sections_)) {
    out.reason = "section id " + std::to_string(id) + " >= " + std::to_string(max_sections_);
    return out;
  }
  auto it = estimators_.try_emplace(id, config_).first;
  estimation::ModelFreeResult r;
  try {
    r = it->second.update(contour, world_T_probe);
  } catch (const std::exception& e) {  // the estimator reports bad data by status; be safe anyway
    out.reason = e.what();
    return out;
  }
  out.health = r.status.health;
  out.reason = r.status.health == estimation::Health::Ok ? std::string() : r.status.reason;
  if (!out.hasNormals()) return out;
  if (config_.resampling.smooth_points)
    out.contour = Contour{r.points, r.normals};
  else
    out.contour = Contour{contour.points, estimation::normalsAtContourVertices(r, contour.points)};
  return out;
}

}  // namespace sonoservo::pipeline
