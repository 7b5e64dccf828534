#include "sonoservo/sim/scenario.hpp"

#include <algorithm>
#include <filesystem>

namespace sonoservo::sim {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

void requireOneOf(const std::string& value, const std::vector<std::string>& allowed, const std::string& path) {
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    throw ConfigError(path + ": '" + value + "' is not supported (use one of: " + joined(allowed) + ")");
}

std::vector<TargetSpec> parseTargets(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) throw ConfigError("targets: expected a non-empty list of {pose: [...]}");
  std::vector<TargetSpec> targets;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YamlFields t(node[i], "targets[" + std::to_string(i) + "]");
    t.allowOnly({"pose", "hold", "seed_point"});
    TargetSpec spec;
    spec.pose = Pose::fromVector(sixVector(t.node("pose"), t.keyPath("pose")));
    spec.hold_iterations = t.integer("hold", 0);
    if (spec.hold_iterations < 0) throw ConfigError(t.keyPath("hold") + ": must be >= 0");
    if (t.has("seed_point")) {
      const auto seed = t.numbers("seed_point", 2);
      spec.seed_point = Eigen::Vector2d(seed[0], seed[1]);
    }
    targets.push_back(spec);
  }
  return targets;
}

ControlSettings parseControl(const YAML::Node& node) {
  ControlSettings c;
  if (!node || node.IsNull()) return c;
  const YamlFields f(node, "control");
  f.allowOnly({"gain", "period", "max_iterations", "tolerance", "max_linear_velocity", "max_angular_velocity",
               "max_condition", "run_to_horizon"});
  c.law.gain = f.number("gain", c.law.gain);
  c.law.max_linear_velocity = f.number("max_linear_velocity", c.law.max_linear_velocity);
  c.law.max_angular_velocity = f.number("max_angular_velocity", c.law.max_angular_velocity);
  c.law.max_condition = f.number("max_condition", c.law.max_condition);
  c.period = f.number("period", c.period);
  c.max_iterations = f.integer("max_iterations", c.max_iterations);
  c.tolerance = f.number("tolerance", c.tolerance);
  if (f.has("run_to_horizon")) {
    try {
      c.run_to_horizon = f.node("run_to_horizon").as<bool>();
    } catch (const YAML::Exception&) {
      throw ConfigError("control.run_to_horizon: expected true or false");
    }
  }
  try {
    c.law.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  if (!(c.period > 0)) throw ConfigError("control.period: must be positive (s)");
  if (c.max_iterations < 1) throw ConfigError("control.max_iterations: must be >= 1");
  if (!(c.tolerance > 0)) throw ConfigError("control.tolerance: must be positive");
  return c;
}

NoiseSettings parseNoise(const YAML::Node& node) {
  NoiseSettings n;
  if (!node || node.IsNull()) return n;
  const YamlFields f(node, "noise");
  f.allowOnly({"contour_std", "seed"});
  n.contour_std = f.number("contour_std", 0.0);
  if (n.contour_std < 0) throw ConfigError("noise.contour_std: must be >= 0 (m)");
  const int seed = f.integer("seed", 0);
  if (seed < 0) throw ConfigError("noise.seed: must be >= 0");
  n.seed = static_cast<unsigned long>(seed);
  return n;
}

ExcitationSettings parseExcitation(const YAML::Node& node) {
  ExcitationSettings e;
  if (!node || node.IsNull()) return e;
  const YamlFields f(node, "excitation");
  f.allowOnly({"velocity", "iterations"});
  const auto v = sixVector(f.node("velocity"), "excitation.velocity");
  e.velocity = Eigen::Map<const Twist>(v.data());
  e.iterations = f.integer("iterations");
  if (e.iterations < 0) throw ConfigError("excitation.iterations: must be >= 0");
  return e;
}

}  // namespace

std::vector<std::string> supportedNormalSources() {
  return {"model", "straight_line", "curved_line", "quadric", "kalman"};
}
std::vector<std::string> supportedImagingModes() { return {"contour", "bmode", "binary"}; }

Scenario scenarioFromYaml(const YAML::Node& root, const std::string& name) {
  const YamlFields f(root, "");
  f.allowOnly({"phantom", "probe", "targets", "features", "sections", "normals", "estimator", "excitation",
               "contour_points", "control", "noise", "imaging", "probe_image", "volume", "capture", "description"});
  Scenario s;
  s.name = name;
  if (f.has("volume")) s.volume = f.node("volume");
  if (!f.has("phantom") && !f.has("volume"))
    throw ConfigError("phantom: missing (required unless a volume is the image source)");
  if (f.has("phantom")) {
    try {
      s.phantom = phantom::phantomFromYaml(f.node("phantom"));
    } catch (const phantom::InvalidPhantom& e) {
      throw ConfigError(std::string("phantom: ") + e.what());
    }
  }
  const YamlFields probe(f.node("probe"), "probe");
  probe.allowOnly({"start_pose"});
  s.start_pose = Pose::fromVector(sixVector(probe.node("start_pose"), "probe.start_pose"));
  s.targets = parseTargets(f.node("targets"));
  s.feature_names = f.texts("features");
  s.sections = f.integer("sections", 1);
  try {
    (void)s.featureSet();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("features: ") + e.what());
  }
  s.normals = f.text("normals", "model");
  requireOneOf(s.normals, supportedNormalSources(), "normals");
  if (s.normals == "model" && !s.hasPhantom())
    throw ConfigError("normals: 'model' needs the analytic phantom (a volume has no model normals; use an estimator)");
  if (f.has("estimator")) s.estimator = f.node("estimator");
  if (f.has("estimator") && s.normals == "model")
    throw ConfigError("estimator: only used when normals is a model-free estimator");
  s.excitation = parseExcitation(f.has("excitation") ? f.node("excitation") : YAML::Node());
  if (s.normals != "model" && (s.excitation.iterations == 0 || s.excitation.velocity.isZero()))
    throw ConfigError("excitation: model-free normals (normals: " + s.normals +
                      ") need an open-loop excitation {velocity: [6 values], iterations: n} with out-of-plane motion");
  s.contour_points = f.integer("contour_points", 400);
  if (s.contour_points < 8) throw ConfigError("contour_points: must be >= 8");
  s.control = parseControl(f.has("control") ? f.node("control") : YAML::Node());
  s.noise = parseNoise(f.has("noise") ? f.node("noise") : YAML::Node());
  s.imaging = f.text("imaging", "contour");
  requireOneOf(s.imaging, supportedImagingModes(), "imaging");
  if (f.has("probe_image")) s.probe_image = f.node("probe_image");
  if (f.has("probe_image") && s.imaging == "contour")
    throw ConfigError("probe_image: only used with imaging: bmode or binary");
  if (f.has("volume") && s.imaging == "contour")
    throw ConfigError("volume: a volume is imaged; use imaging: bmode (intensity or labels) or binary (labels)");
  s.capture = f.text("capture", s.imaging == "contour" ? "exact" : "image");
  requireOneOf(s.capture, {"image", "exact"}, "capture");
  if (s.capture == "image" && s.imaging == "contour")
    throw ConfigError("capture: 'image' needs an imaging mode (bmode or binary)");
  if (s.capture == "exact" && !s.hasPhantom()) throw ConfigError("capture: 'exact' needs the analytic phantom");
  return s;
}

Scenario loadScenarioFile(const std::string& path) {
  std::error_code error;  // not the throwing overload: a name too long is a bad path, not a crash
  if (!std::filesystem::exists(path, error))
    throw ConfigError("scenario file '" + path + "' does not exist" + (error ? " (" + error.message() + ")" : ""));
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("scenario file '" + path + "' is not valid YAML: " + e.what());
  }
  Scenario s = scenarioFromYaml(root, std::filesystem::path(path).stem().string());
  s.directory = std::filesystem::absolute(path).parent_path().string();
  return s;
}

}  // namespace sonoservo::sim
