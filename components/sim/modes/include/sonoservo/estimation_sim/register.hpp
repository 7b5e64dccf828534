#pragma once
// Makes the model-free normal estimators available to the simulator as `normals:` values
// (straight_line, curved_line, quadric, kalman) with the scenario's `estimator:` settings.
#include <yaml-cpp/yaml.h>

#include "sonoservo/estimation/model_free_normals.hpp"

namespace sonoservo::estimation_sim {

void registerNormalSources();

/// The estimator configuration a scenario asks for: the thesis tuning of the method, overridden
/// by any key of the `estimator:` map (keys and units in docs/formats.md). Throws sim::ConfigError.
estimation::ModelFreeConfig configFromYaml(const std::string& method, const YAML::Node& estimator, int points);

}  // namespace sonoservo::estimation_sim
