#include "sonoservo/config/scenario.hpp"

#include <algorithm>
#include <filesystem>

#include "parsers.hpp"
#include "yaml_fields.hpp"

namespace sonoservo::config {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

// The index of `value` in `allowed` (the enum's order), or a ConfigError listing the choices.
std::size_t oneOf(const std::string& value, const std::vector<std::string>& allowed, const std::string& path) {
  const auto it = std::find(allowed.begin(), allowed.end(), value);
  if (it == allowed.end())
    throw ConfigError(path + ": '" + value + "' is not supported (use one of: " + joined(allowed) + ")");
  return static_cast<std::size_t>(it - allowed.begin());
}

YAML::Node optionalNode(const YamlFields& f, const std::string& key) { return f.has(key) ? f.node(key) : YAML::Node(); }

void parseWorld(const YamlFields& f, const std::filesystem::path& directory, ScenarioPart part, WorldConfig& w) {
  const bool whole = part == ScenarioPart::Whole;
  if (f.has("volume")) w.volume = detail::parseVolume(f.node("volume"), directory);
  if (whole && !f.has("phantom") && !f.has("volume"))
    throw ConfigError("phantom: missing (required unless a volume is the image source)");
  if (f.has("phantom")) {
    try {
      w.phantom = phantom::phantomFromYaml(f.node("phantom"));
    } catch (const phantom::InvalidPhantom& e) {
      throw ConfigError(std::string("phantom: ") + e.what());
    }
  }
  if (whole || f.has("probe")) {
    const YamlFields probe(f.node("probe"), "probe");
    probe.allowOnly({"start_pose"});
    w.start_pose = Pose::fromVector(sixVector(probe.node("start_pose"), "probe.start_pose"));
  }
  w.imaging = static_cast<ImagingMode>(oneOf(f.text("imaging", "contour"), supportedImagingModes(), "imaging"));
  w.contour_points = f.integer("contour_points", 400);
  if (w.contour_points < 8) throw ConfigError("contour_points: must be >= 8");
  if (w.contour_points > 100000) throw ConfigError("contour_points: at most 100000");
  w.noise = detail::parseNoise(optionalNode(f, "noise"));
  if (f.has("probe_image") && w.imaging == ImagingMode::Contour)
    throw ConfigError("probe_image: only used with imaging: bmode or binary");
  if (f.has("volume") && w.imaging == ImagingMode::Contour)
    throw ConfigError("volume: a volume is imaged; use imaging: bmode (intensity or labels) or binary (labels)");
  if (f.has("motion")) w.motion = detail::parseMotion(f.node("motion"));
}

// `hand_eye: {flange_T_probe: [6], error: [6]}`: the truth (world) and the controller's estimate
// of it, truth * error (servo).
void parseHandEye(const YAML::Node& node, Scenario& s) {
  const YamlFields f(node, "hand_eye");
  f.allowOnly({"flange_T_probe", "error"});
  const Pose truth = Pose::fromVector(sixVector(f.node("flange_T_probe"), "hand_eye.flange_T_probe"));
  const Pose error = f.has("error") ? Pose::fromVector(sixVector(f.node("error"), "hand_eye.error")) : Pose();
  if (!truth.allFinite() || !error.allFinite()) throw ConfigError("hand_eye: poses must be finite");
  if (error.translation.norm() > 0.1 || rotationToVector(error.rotation).norm() > 0.5)
    throw ConfigError("hand_eye.error: at most 0.1 m and 0.5 rad (a calibration error, not a different mounting)");
  s.world.flange_T_probe = truth;
  s.servo.flange_T_probe = truth * error;
}

// `contact:` and its sensor, after probe_image (the face spans the image unless said otherwise).
void parseBody(const YamlFields& f, ScenarioPart part, WorldConfig& w) {
  if (f.has("contact")) w.contact = detail::parseContact(f.node("contact"), w);
  if (f.has("force_sensor") && !w.contact)
    throw ConfigError("force_sensor: only with contact: (a force sensor measures the contact with the body)");
  if (part == ScenarioPart::Whole && f.has("force") && !w.contact)
    throw ConfigError("force: needs contact: in a simulation (there is no force without a body to touch)");
  w.force_sensor = detail::parseForceSensor(optionalNode(f, "force_sensor"));
}

void parseServo(const YamlFields& f, const WorldConfig& world, ScenarioPart part, ServoConfig& s) {
  const bool whole = part == ScenarioPart::Whole;
  s.feature_names = f.texts("features");
  s.sections = f.integer("sections", 1);
  try {
    (void)s.featureSet();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("features: ") + e.what());
  }
  s.contour_points = world.contour_points;
  s.normals = static_cast<NormalSource>(oneOf(f.text("normals", "model"), supportedNormalSources(), "normals"));
  if (whole && !s.modelFree() && !world.hasPhantom())
    throw ConfigError("normals: 'model' needs the analytic phantom (a volume has no model normals; use an estimator)");
  if (f.has("estimator") && !s.modelFree())
    throw ConfigError("estimator: only used when normals is a model-free estimator");
  if (s.modelFree()) s.estimator = detail::parseEstimator(s.normals, optionalNode(f, "estimator"), s.contour_points);
  s.excitation = detail::parseExcitation(optionalNode(f, "excitation"));
  if (s.modelFree() && (s.excitation.iterations == 0 || s.excitation.velocity.isZero()))
    throw ConfigError("excitation: model-free normals (normals: " + normalSourceName(s.normals) +
                      ") need an open-loop excitation {velocity: [6 values], iterations: n} with out-of-plane motion");
  s.control = detail::parseControl(optionalNode(f, "control"));
  if (f.has("compensation")) s.compensation = detail::parseCompensation(f.node("compensation"));
  if (f.has("force")) {
    s.force = detail::parseForce(f.node("force"));
    s.control.law.excluded_axis = s.force->axis;
  }
  s.segmentation.snake.output_points = s.contour_points;
  s.segmentation.method = world.imaging == ImagingMode::BMode    ? Segmentation::Snake
                          : world.imaging == ImagingMode::Binary ? Segmentation::Threshold
                                                                 : Segmentation::None;
  if (s.segmentation.method == Segmentation::Snake && s.sections > 1 && whole && !world.hasPhantom())
    throw ConfigError(
        "sections: " + std::to_string(s.sections) +
        " on B-mode images: the snakes start from the phantom's exact sections (a seed point starts one)");
  const bool imaged = world.imaging != ImagingMode::Contour;
  s.capture = static_cast<Capture>(oneOf(f.text("capture", imaged ? "image" : "exact"), {"image", "exact"}, "capture"));
  if (s.capture == Capture::Image && !imaged)
    throw ConfigError("capture: 'image' needs an imaging mode (bmode or binary)");
  if (whole && s.capture == Capture::Exact && !world.hasPhantom())
    throw ConfigError("capture: 'exact' needs the analytic phantom");
  // L(s*) is known only where the target's normals are: the model's, on the exact target section.
  // A model-free estimator has none there before the probe has been there.
  if (s.control.interaction != InteractionChoice::Current && (s.modelFree() || s.capture != Capture::Exact))
    throw ConfigError(std::string("control.interaction: '") + std::string(toString(s.control.interaction)) +
                      "' needs L at the target, which only model normals on the exact target section give "
                      "(normals: model, capture: exact)");
}

}  // namespace

Scenario scenarioFromYaml(const YAML::Node& root, const std::string& name, const std::string& directory,
                          ScenarioPart part) {
  const YamlFields f(root, "");
  f.allowOnly({"phantom",     "probe",       "targets",        "features",    "sections",     "normals",
               "estimator",   "excitation",  "contour_points", "control",     "noise",        "imaging",
               "probe_image", "volume",      "capture",        "contact",     "force_sensor", "force",
               "hand_eye",    "description", "motion",         "compensation"});
  Scenario s;
  s.name = name;
  s.directory = directory;
  parseWorld(f, directory, part, s.world);
  s.targets = detail::parseTargets(f.node("targets"));
  parseServo(f, s.world, part, s.servo);
  detail::parseProbeImage(optionalNode(f, "probe_image"), s.world, s.servo);
  parseBody(f, part, s.world);
  if (f.has("hand_eye")) parseHandEye(f.node("hand_eye"), s);
  return s;
}

Scenario loadScenarioFile(const std::string& path, ScenarioPart part) {
  std::error_code error;  // not the throwing overload: a name too long is a bad path, not a crash
  if (!std::filesystem::exists(path, error))
    throw ConfigError("scenario file '" + path + "' does not exist" + (error ? " (" + error.message() + ")" : ""));
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("scenario file '" + path + "' is not valid YAML: " + e.what());
  }
  return scenarioFromYaml(root, std::filesystem::path(path).stem().string(),
                          std::filesystem::absolute(path).parent_path().string(), part);
}

}  // namespace sonoservo::config
