// The servo's keys of a scenario: control, force, excitation, targets, estimator.
#include <algorithm>

#include "parsers.hpp"
#include "yaml_fields.hpp"

namespace sonoservo::config::detail {
namespace {

bool boolean(const YamlFields& f, const std::string& key) {
  try {
    return f.node(key).as<bool>();
  } catch (const YAML::Exception&) {
    throw ConfigError(f.keyPath(key) + ": expected true or false");
  }
}

}  // namespace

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

ForceLoopParameters parseForce(const YAML::Node& node) {
  const YamlFields f(node, "force");
  f.allowOnly({"axis", "desired", "gain", "max", "max_speed", "approach_speed", "approach_distance", "retract_speed",
               "contact_lost_below", "priority"});
  ForceLoopParameters p;
  const std::string axis = f.text("axis", "y");
  if (axis != "x" && axis != "y" && axis != "z")
    throw ConfigError("force.axis: '" + axis + "' is not a translation of the probe (use x, y or z)");
  p.axis = axis[0] - 'x';
  p.desired = f.number("desired");
  p.gain = f.number("gain", p.gain);
  p.max = f.number("max");
  p.max_speed = f.number("max_speed", p.max_speed);
  p.approach_speed = f.number("approach_speed", p.approach_speed);
  p.approach_distance = f.number("approach_distance", p.approach_distance);
  p.retract_speed = f.number("retract_speed", p.retract_speed);
  p.contact_lost_below = f.number("contact_lost_below", std::min(p.contact_lost_below, p.desired / 2));
  if (f.has("priority")) {
    const YamlFields priority(f.node("priority"), "force.priority");
    priority.allowOnly({"above", "below"});
    p.priority_above = priority.number("above");
    p.priority_below = priority.number("below");
  }
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  if (p.max_speed > 0.1 || p.approach_speed > 0.05 || p.retract_speed > 0.1)
    throw ConfigError("force: speeds at most 0.1 m/s (max_speed, retract_speed), 0.05 m/s (approach_speed)");
  return p;
}

ControlSettings parseControl(const YAML::Node& node) {
  ControlSettings c;
  if (!node || node.IsNull()) return c;
  const YamlFields f(node, "control");
  f.allowOnly({"gain", "period", "max_iterations", "tolerance", "max_linear_velocity", "max_angular_velocity",
               "max_condition", "run_to_horizon", "stall_frames", "stall_ratio", "interaction"});
  c.law.gain = f.number("gain", c.law.gain);
  try {
    c.interaction = parseInteractionChoice(f.text("interaction", "current"));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("control.interaction: ") + e.what());
  }
  c.law.max_linear_velocity = f.number("max_linear_velocity", c.law.max_linear_velocity);
  c.law.max_angular_velocity = f.number("max_angular_velocity", c.law.max_angular_velocity);
  c.law.max_condition = f.number("max_condition", c.law.max_condition);
  c.period = f.number("period", c.period);
  c.max_iterations = f.integer("max_iterations", c.max_iterations);
  c.tolerance = f.number("tolerance", c.tolerance);
  if (f.has("run_to_horizon")) c.run_to_horizon = boolean(f, "run_to_horizon");
  c.stall_frames = f.integer("stall_frames", c.stall_frames);
  c.stall_ratio = f.number("stall_ratio", c.stall_ratio);
  if (c.stall_frames < 0) throw ConfigError("control.stall_frames: must be >= 0 (0: off)");
  if (!(c.stall_ratio > 0 && c.stall_ratio < 1)) throw ConfigError("control.stall_ratio: must lie in (0, 1)");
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

estimation::ModelFreeConfig parseEstimator(NormalSource source, const YAML::Node& node, int points) {
  estimation::ModelFreeConfig c = estimation::ModelFreeConfig::defaultsFor(estimationMethod(source));
  c.resampling.point_count = points;
  if (node && !node.IsNull()) {
    const YamlFields f(node, "estimator");
    f.allowOnly({"beta", "beta0", "f0", "epsilon0", "n_ls", "segment_points", "start_up", "length_scale",
                 "kalman_measurement_sigma", "kalman_process_sigma", "tangent", "fourier_harmonics", "smooth_points",
                 "k_guard", "k_max", "max_point_jump", "outlier_angle", "outlier_window", "update_min_motion"});
    auto& e = c.estimator;
    e.beta = f.number("beta", e.beta);
    if (f.has("beta0")) e.beta0 = f.number("beta0");
    e.f0 = f.number("f0", e.f0);
    e.epsilon0 = f.number("epsilon0", e.epsilon0);
    e.n_ls = f.integer("n_ls", e.n_ls);
    e.segment_points = f.integer("segment_points", e.segment_points);
    e.length_scale = f.number("length_scale", e.length_scale);
    e.kalman_measurement_sigma = f.number("kalman_measurement_sigma", e.kalman_measurement_sigma);
    e.kalman_process_sigma = f.number("kalman_process_sigma", e.kalman_process_sigma);
    try {
      if (f.has("start_up")) e.start_up = estimation::parseStartUp(f.text("start_up"));
      if (f.has("k_guard")) c.guard.mode = estimation::parseKGuardMode(f.text("k_guard"));
    } catch (const std::invalid_argument& err) {
      throw ConfigError(std::string("estimator: ") + err.what());
    }
    c.guard.k_max = f.number("k_max", c.guard.k_max);
    c.outliers.max_angle = f.number("outlier_angle", c.outliers.max_angle);
    c.outliers.window = f.integer("outlier_window", c.outliers.window);
    c.health.max_point_jump = f.number("max_point_jump", c.health.max_point_jump);
    c.gate.min_motion = f.number("update_min_motion", c.gate.min_motion);
    const std::string tangent = f.text("tangent", "central_difference");
    if (tangent == "fourier") {
      c.resampling.tangent_source = estimation::TangentSource::FourierSmoothed;
    } else if (tangent != "central_difference") {
      throw ConfigError("estimator.tangent: '" + tangent + "' is not supported (use central_difference or fourier)");
    }
    c.resampling.fourier_harmonics = f.integer("fourier_harmonics", c.resampling.fourier_harmonics);
    if (f.has("smooth_points")) c.resampling.smooth_points = boolean(f, "smooth_points");
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& err) {
    throw ConfigError(std::string("estimator: ") + err.what());
  }
  return c;
}

}  // namespace sonoservo::config::detail
