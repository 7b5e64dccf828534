#pragma once
// Model-free normals for the sections of a frame (METHOD 9), the one stage the simulated loop and
// the graph's estimation component share: one estimator per section id (10.3: each section has
// its own surface), bounded in number. The features and L are computed on the contour as
// delivered, the polygon s* comes from, so the estimated normals are carried back to its vertices
// (estimation::normalsAtContourVertices); with `smooth_points` the user asked for the estimator's
// low-passed resampling itself and gets those points.
#include <cstdint>
#include <map>
#include <string>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/estimation/model_free_normals.hpp"

namespace sonoservo::pipeline {

struct SectionEstimate {
  Contour contour;  ///< points and one normal per point (probe frame); empty on Fault
  estimation::Health health = estimation::Health::Fault;
  std::string reason;  ///< why not Ok (empty when Ok)
  /// Normals were given but are provisional (the estimator's start-up, METHOD 9.9).
  bool warmingUp() const { return health == estimation::Health::WarmingUp; }
  /// Normals were given (Ok, Degraded or WarmingUp); a Fault gives none.
  bool hasNormals() const { return health != estimation::Health::Fault; }
};

class SectionNormals {
 public:
  /// `max_sections` bounds the section ids accepted (ids come from outside the process).
  /// Throws std::invalid_argument for a config that does not validate or max_sections < 1.
  SectionNormals(estimation::ModelFreeConfig config, int max_sections);

  /// Normals for section `id` of a frame taken at `world_T_probe` (odometry at acquisition). Never
  /// throws for bad data: a contour the estimator cannot use, or an id >= max_sections, is a Fault.
  SectionEstimate update(std::uint32_t id, const Contour& contour, const Pose& world_T_probe);

  void reset() { estimators_.clear(); }
  const estimation::ModelFreeConfig& config() const { return config_; }

 private:
  estimation::ModelFreeConfig config_;
  int max_sections_;
  std::map<std::uint32_t, estimation::ModelFreeNormals> estimators_;
};

}  // namespace sonoservo::pipeline
