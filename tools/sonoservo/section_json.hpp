#pragma once
// JSON views of one section shared by `inspect` and `features`.
#include <nlohmann/json.hpp>

#include "sonoservo/core/features.hpp"

namespace sonoservo::cli {

/// {"moments": {"m00":..}, "features": {...}, "interaction": {...} (if normals),
///  "undefined_features": {"name": "reason"}}; undefined values are null.
nlohmann::json sectionJson(const SectionFeatures& f);
nlohmann::json pointsJson(const std::vector<Eigen::Vector2d>& points);
nlohmann::json normalsJson(const std::vector<Eigen::Vector3d>& normals);

}  // namespace sonoservo::cli
