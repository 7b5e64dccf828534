#pragma once
// The parsers of the scenario's sections, one per key (internal to the configuration library).
// Each takes the key's node (null when absent) and throws ConfigError naming the key.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "sonoservo/config/scenario.hpp"

namespace sonoservo::config::detail {

ControlSettings parseControl(const YAML::Node& node);
/// `force:`, the force loop of hybrid control (METHOD 10.4).
ForceLoopParameters parseForce(const YAML::Node& node);
NoiseSettings parseNoise(const YAML::Node& node);
ExcitationSettings parseExcitation(const YAML::Node& node);
std::vector<TargetSpec> parseTargets(const YAML::Node& node);
/// `estimator:` over the thesis tuning of `source` (model-free), with `points` resampled points.
estimation::ModelFreeConfig parseEstimator(NormalSource source, const YAML::Node& node, int points);
/// `probe_image:`: the image physics and geometry into `world`, the segmentation keys into `servo`.
void parseProbeImage(const YAML::Node& node, WorldConfig& world, ServoConfig& servo);
/// `contact:` (the face width defaults to the image width of `world`, whose probe_image is parsed).
ContactSettings parseContact(const YAML::Node& node, const WorldConfig& world);
/// `force_sensor:` (null: the defaults).
ForceSensorSettings parseForceSensor(const YAML::Node& node);
/// `motion:`, the object's motion (periodic or waypoints).
ObjectMotion parseMotion(const YAML::Node& node);
/// `compensation:`, none | kalman | periodic, or a map {type, parameters}.
MotionCompensationParameters parseCompensation(const YAML::Node& node);
/// `volume:`; relative files are resolved against `directory`.
VolumeSpec parseVolume(const YAML::Node& node, const std::filesystem::path& directory);

}  // namespace sonoservo::config::detail
