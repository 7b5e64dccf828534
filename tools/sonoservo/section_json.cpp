#include "section_json.hpp"

#include <cmath>

namespace sonoservo::cli {
namespace {
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

nlohmann::json sectionJson(const SectionFeatures& f) {
  nlohmann::json j;
  for (int i = 0; i <= 3; ++i)
    for (int k = 0; i + k <= 3; ++k) {
      // Appended piecewise: gcc 12's "const char* + std::string&&" trips a false -Wrestrict (PR 105329).
      std::string key("m");
      key.append(std::to_string(i)).append(std::to_string(k));
      j["moments"][key] = f.moments(i, k);
    }
  j["undefined_features"] = nlohmann::json::object();
  for (Feature feature : kAllFeatures) {
    const std::string name(featureName(feature));
    const int i = static_cast<int>(feature);
    // l1's value stays meaningful for a disc; only its row is undefined.
    const bool value_defined = f.usable(feature) || feature == Feature::L1 || feature == Feature::L1OverSqrtA;
    j["features"][name] = value_defined ? number(f.value[i]) : nlohmann::json();
    if (!f.usable(feature)) j["undefined_features"][name] = *f.undefined_reason[i];
    if (f.has_interaction) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 6; ++c) row.push_back(number(f.interaction[i][c]));
      j["interaction"][name] = f.usable(feature) ? row : nlohmann::json();
    }
  }
  return j;
}

nlohmann::json pointsJson(const std::vector<Eigen::Vector2d>& points) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : points) a.push_back({p.x(), p.y()});
  return a;
}

nlohmann::json normalsJson(const std::vector<Eigen::Vector3d>& normals) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& n : normals) a.push_back({n.x(), n.y(), n.z()});
  return a;
}

}  // namespace sonoservo::cli
