// The YAML phantom format (task brief, "YAML phantom format"):
//   shapes: [ {type: sphere, radius, pose?}, {type: ellipsoid, semi_axes: [3], pose?},
//             {type: cylinder, radius, half_length, pose?} ]
//   combine: union   (optional)
// Every error names the offending key, e.g. "shapes[1].semi_axes: expected 3 numbers".
#include <cmath>
#include <set>
#include <string>

#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::phantom {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& problem) {
  throw InvalidPhantom("phantom: " + key + ": " + problem);
}

double readNumber(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(key, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail(key, "expected a finite number, got '" + node.Scalar() + "'");
  return value;
}

double readPositive(const YAML::Node& map, const std::string& field, const std::string& prefix) {
  const std::string key = prefix + "." + field;
  if (!map[field]) fail(key, "missing (required)");
  const double value = readNumber(map[field], key);
  if (value <= 0.0) fail(key, "expected a positive size, got " + map[field].Scalar());
  return value;
}

std::vector<double> readNumbers(const YAML::Node& node, std::size_t count, const std::string& key) {
  const std::string expectation = "expected " + std::to_string(count) + " numbers";
  if (!node.IsSequence() || node.size() != count) fail(key, expectation);
  std::vector<double> values;
  for (std::size_t k = 0; k < count; ++k) values.push_back(readNumber(node[k], key + "[" + std::to_string(k) + "]"));
  return values;
}

Pose readPose(const YAML::Node& map, const std::string& prefix) {
  if (!map["pose"]) return Pose::identity();
  const std::vector<double> v = readNumbers(map["pose"], 6, prefix + ".pose");
  return Pose::fromVector(Vector6d(Eigen::Map<const Vector6d>(v.data())));
}

void rejectUnknownKeys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& prefix) {
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (!allowed.count(key)) fail(prefix.empty() ? key : prefix + "." + key, "unknown key");
  }
}

std::unique_ptr<Shape> readShape(const YAML::Node& node, const std::string& prefix) {
  if (!node.IsMap()) fail(prefix, "expected a map with a 'type' key");
  if (!node["type"]) fail(prefix + ".type", "missing (required)");
  if (!node["type"].IsScalar()) fail(prefix + ".type", "expected sphere, ellipsoid or cylinder");
  const std::string type = node["type"].Scalar();
  if (type == "sphere") {
    rejectUnknownKeys(node, {"type", "radius", "pose"}, prefix);
    return makeSphere(readPositive(node, "radius", prefix), readPose(node, prefix));
  }
  if (type == "ellipsoid") {
    rejectUnknownKeys(node, {"type", "semi_axes", "pose"}, prefix);
    const std::string key = prefix + ".semi_axes";
    if (!node["semi_axes"]) fail(key, "missing (required)");
    const std::vector<double> axes = readNumbers(node["semi_axes"], 3, key);
    for (std::size_t k = 0; k < 3; ++k) {
      if (axes[k] <= 0.0) fail(key + "[" + std::to_string(k) + "]", "expected a positive size");
    }
    return makeEllipsoid(Eigen::Vector3d(axes[0], axes[1], axes[2]), readPose(node, prefix));
  }
  if (type == "cylinder") {
    rejectUnknownKeys(node, {"type", "radius", "half_length", "pose"}, prefix);
    const double radius = readPositive(node, "radius", prefix);
    const double half_length = readPositive(node, "half_length", prefix);
    return makeCylinder(radius, half_length, readPose(node, prefix));
  }
  fail(prefix + ".type", "unknown shape type '" + type + "' (expected sphere, ellipsoid or cylinder)");
}

}  // namespace

Phantom phantomFromYaml(const YAML::Node& node) {
  if (!node || !node.IsMap()) fail("(root)", "expected a map with a 'shapes' list");
  rejectUnknownKeys(node, {"shapes", "combine"}, "");
  if (node["combine"]) {
    if (!node["combine"].IsScalar() || node["combine"].Scalar() != "union") {
      fail("combine", "only 'union' is supported");
    }
  }
  const YAML::Node shapes = node["shapes"];
  if (!shapes) fail("shapes", "missing (required)");
  if (!shapes.IsSequence() || shapes.size() == 0) fail("shapes", "expected a non-empty list of shapes");
  Phantom phantom;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const std::string prefix = "shapes[" + std::to_string(k) + "]";
    try {
      phantom.add(readShape(shapes[k], prefix));
    } catch (const InvalidPhantom& e) {
      // Constructor checks (e.g. a pose that is not rigid) do not know the key path: add it.
      const std::string message = e.what();
      if (message.rfind("phantom: ", 0) == 0) throw;
      fail(prefix, message);
    }
  }
  return phantom;
}

Phantom loadPhantomFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InvalidPhantom("phantom file '" + path + "': cannot be read as YAML: " + e.what());
  }
  // A scenario file embeds the phantom under `phantom:`; a phantom file holds `shapes:` itself.
  const YAML::Node& document = root;  // const access: look-ups must not insert keys
  try {
    if (document.IsMap() && !document["shapes"] && document["phantom"]) return phantomFromYaml(document["phantom"]);
    return phantomFromYaml(document);
  } catch (const InvalidPhantom& e) {
    throw InvalidPhantom(std::string(e.what()) + " (in '" + path + "')");
  }
}

}  // namespace sonoservo::phantom
