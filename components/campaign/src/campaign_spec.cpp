#include <sonoservo/campaign/campaign_spec.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "sonoservo/config/config_error.hpp"

namespace sonoservo::campaign {

using config::ConfigError;

namespace {

void allowOnly(const YAML::Node& map, const std::string& path, const std::set<std::string>& keys) {
  if (!map.IsMap()) throw ConfigError((path.empty() ? "the campaign" : path) + ": expected a map");
  for (const auto& entry : map) {
    const auto key = entry.first.as<std::string>();
    if (!keys.contains(key)) throw ConfigError("unknown key '" + (path.empty() ? key : path + "." + key) + "'");
  }
}

double number(const YAML::Node& map, const std::string& key, const std::string& path, double fallback) {
  if (!map[key]) return fallback;
  try {
    const double v = map[key].as<double>();
    if (!std::isfinite(v)) throw ConfigError(path + key + ": not a finite number");
    return v;
  } catch (const YAML::Exception&) {
    throw ConfigError(path + key + ": not a number");
  }
}

}  // namespace

void CampaignSpec::validate() const {
  if (scenario.empty()) throw ConfigError("scenario: required");
  if (runs < 1 || runs > 100000) throw ConfigError("runs: " + std::to_string(runs) + " outside [1, 100000]");
  if (!(position >= 0 && position <= 1.0)) throw ConfigError("start.position: must be in [0, 1] m");
  if (!(rotation >= 0 && rotation <= M_PI)) throw ConfigError("start.rotation: must be in [0, pi] rad");
  if (contourStd && !(contourStd->first >= 0 && contourStd->second >= contourStd->first && contourStd->second <= 0.01))
    throw ConfigError("noise.contour_std: [low, high] with 0 <= low <= high <= 0.01 m");
  if (!(successPosition > 0) || !(successRotation > 0)) throw ConfigError("success: position and rotation must be > 0");
}

CampaignSpec loadCampaignFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError("cannot read campaign file '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw ConfigError("campaign file '" + path + "': " + e.what());
  }
  allowOnly(root, "", {"description", "scenario", "runs", "seed", "start", "noise", "success"});
  CampaignSpec s;
  if (!root["scenario"]) throw ConfigError("scenario: required");
  const std::filesystem::path scenario = root["scenario"].as<std::string>();
  s.scenario = (scenario.is_absolute() ? scenario : std::filesystem::path(path).parent_path() / scenario).string();
  const double runs = number(root, "runs", "", 100);
  if (runs != std::floor(runs)) throw ConfigError("runs: not an integer");
  s.runs = static_cast<int>(std::clamp(runs, -1.0, 1e6));
  const double seed = number(root, "seed", "", 1);
  if (seed < 0 || seed != std::floor(seed) || seed > 9e15) throw ConfigError("seed: a non-negative integer");
  s.seed = static_cast<std::uint64_t>(seed);
  if (const auto start = root["start"]) {
    allowOnly(start, "start", {"around", "position", "rotation"});
    if (start["around"]) {
      const auto around = start["around"].as<std::string>();
      if (around != "target" && around != "start") throw ConfigError("start.around: 'target' or 'start'");
      s.around = around == "target" ? CampaignSpec::Around::Target : CampaignSpec::Around::Start;
    }
    s.position = number(start, "position", "start.", 0);
    s.rotation = number(start, "rotation", "start.", 0);
  }
  if (const auto noise = root["noise"]) {
    allowOnly(noise, "noise", {"contour_std"});
    const auto range = noise["contour_std"];
    if (!range || !range.IsSequence() || range.size() != 2) throw ConfigError("noise.contour_std: [low, high] in m");
    s.contourStd = std::pair(range[0].as<double>(), range[1].as<double>());
  }
  if (const auto success = root["success"]) {
    allowOnly(success, "success", {"position", "rotation"});
    s.successPosition = number(success, "position", "success.", s.successPosition);
    s.successRotation = number(success, "rotation", "success.", s.successRotation);
  }
  s.validate();
  return s;
}

}  // namespace sonoservo::campaign
