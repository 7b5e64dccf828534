// `motion:`, the object's motion (issue #13; core/object_motion.hpp):
//   {type: periodic, amplitude: [x, y, z, tux, tuy, tuz], period: s, phase: rad, centre: [x, y, z]}
//   {type: waypoints, times: [s, ...], poses: [[x, y, z, tux, tuy, tuz], ...], centre: [x, y, z]}
#include "parsers.hpp"
#include "yaml_fields.hpp"

namespace sonoservo::config::detail {
namespace {

constexpr std::size_t kMaxWaypoints = 10000;  // bounded before anything is read into memory

Eigen::Vector3d centreOf(const YamlFields& f) {
  if (!f.has("centre")) return Eigen::Vector3d::Zero();
  const auto c = f.numbers("centre", 3);
  return {c[0], c[1], c[2]};
}

ObjectMotion parseWaypoints(const YamlFields& f) {
  f.allowOnly({"type", "times", "poses", "centre"});
  const YAML::Node times = f.node("times"), poses = f.node("poses");
  if (!times.IsSequence() || times.size() == 0 || times.size() > kMaxWaypoints)
    throw ConfigError("motion.times: expected a list of 1 to " + std::to_string(kMaxWaypoints) + " times (s)");
  if (!poses.IsSequence() || poses.size() != times.size())
    throw ConfigError("motion.poses: expected one pose per time (" + std::to_string(times.size()) + ")");
  std::vector<double> t;
  std::vector<Vector6d> d;
  for (std::size_t i = 0; i < times.size(); ++i) {
    std::string at = "[";  // built by append: GCC 12's -Wrestrict misfires on "literal" + string here
    at.append(std::to_string(i)).append("]");
    try {
      t.push_back(times[i].as<double>());
    } catch (const YAML::Exception&) {
      throw ConfigError(std::string("motion.times").append(at).append(": expected a number"));
    }
    const auto v = sixVector(poses[i], std::string("motion.poses").append(at));
    d.push_back(Eigen::Map<const Vector6d>(v.data()));
  }
  return ObjectMotion::waypoints(std::move(t), std::move(d), centreOf(f));
}

}  // namespace

ObjectMotion parseMotion(const YAML::Node& node) {
  const YamlFields f(node, "motion");
  const std::string type = f.text("type");
  try {
    if (type == "periodic") {
      f.allowOnly({"type", "amplitude", "period", "phase", "centre"});
      const auto a = sixVector(f.node("amplitude"), "motion.amplitude");
      return ObjectMotion::periodic(Eigen::Map<const Vector6d>(a.data()), f.number("period"), f.number("phase", 0.0),
                                    centreOf(f));
    }
    if (type == "waypoints") return parseWaypoints(f);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());  // ObjectMotion names the key
  }
  throw ConfigError("motion.type: '" + type + "' is not supported (use periodic or waypoints)");
}

MotionCompensationParameters parseCompensation(const YAML::Node& node) {
  MotionCompensationParameters c;
  try {
    if (node.IsScalar()) {
      c.type = parseCompensationType(node.Scalar());
    } else {
      const YamlFields f(node, "compensation");
      c.type = parseCompensationType(f.text("type"));
      if (c.type == MotionCompensationParameters::Type::Kalman) {
        f.allowOnly({"type", "process_sigma", "measurement_sigma"});
        c.process_sigma = f.number("process_sigma", c.process_sigma);
        c.measurement_sigma = f.number("measurement_sigma", c.measurement_sigma);
      } else if (c.type == MotionCompensationParameters::Type::Periodic) {
        f.allowOnly({"type", "period", "harmonics", "forgetting"});
        c.period = f.number("period");  // the motion's period: required
        c.harmonics = f.integer("harmonics", c.harmonics);
        c.forgetting = f.number("forgetting", c.forgetting);
      } else {
        f.allowOnly({"type"});
      }
    }
    if (node.IsScalar() && c.type == MotionCompensationParameters::Type::Periodic)
      throw ConfigError("compensation: periodic needs its period ({type: periodic, period: s})");
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  return c;
}

}  // namespace sonoservo::config::detail
