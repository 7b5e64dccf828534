// The world's keys of a scenario: noise, probe_image (with its segmentation keys), volume.
#include "parsers.hpp"
#include "yaml_fields.hpp"

namespace sonoservo::config::detail {
namespace {

// The physical convention: the image lies below the transducer face (y in [0, depth]), centred
// laterally on the probe origin.
void placeBelowTheFace(ImageGeometry& g, double width) { g.origin = {-width / 2, 0.0}; }

void readGeometry(const YamlFields& f, ImageGeometry& g) {
  if (f.has("pixels")) {
    const auto px = f.numbers("pixels", 2);
    if (!(px[0] >= 16 && px[1] >= 16 && px[0] <= 8192 && px[1] <= 8192))
      throw ConfigError("probe_image.pixels: expected 16 .. 8192 x 16 .. 8192");
    g.width_px = static_cast<int>(px[0]);
    g.height_px = static_cast<int>(px[1]);
  }
  const double width = f.number("width", g.width()), depth = f.number("depth", g.depth());
  if (!(width > 0) || !(depth > 0)) throw ConfigError("probe_image.width/depth: must be positive (m)");
  g.spacing_x = width / g.width_px;
  g.spacing_y = depth / g.height_px;
  placeBelowTheFace(g, width);
  if (f.has("origin")) {
    const auto o = f.numbers("origin", 2);
    g.origin = {o[0], o[1]};
  }
}

// `generate: {shape: egg | asymmetric, spacing: m, seed: n}`: the generators of sonoservo_volume.
VolumeGenerator parseGenerator(const YAML::Node& node) {
  const YamlFields g(node, "volume.generate");
  g.allowOnly({"shape", "spacing", "seed"});
  VolumeGenerator spec;
  const std::string shape = g.text("shape");
  if (shape != "egg" && shape != "asymmetric")
    throw ConfigError("volume.generate.shape: '" + shape + "' is not a generator (use egg or asymmetric)");
  spec.shape = shape == "egg" ? VolumeGenerator::Shape::Egg : VolumeGenerator::Shape::Asymmetric;
  spec.box.spacing = g.number("spacing", spec.box.spacing);
  if (!(spec.box.spacing >= 0.05e-3 && spec.box.spacing <= 2e-3))
    throw ConfigError("volume.generate.spacing: expected 5e-5 .. 2e-3 m");
  if (g.has("seed") && spec.shape != VolumeGenerator::Shape::Egg)
    throw ConfigError("volume.generate.seed: only for shape: egg (speckle)");
  const int seed = g.integer("seed", 1);
  if (seed < 0) throw ConfigError("volume.generate.seed: must be >= 0");
  spec.seed = static_cast<std::uint64_t>(seed);
  return spec;
}

}  // namespace

NoiseSettings parseNoise(const YAML::Node& node) {
  NoiseSettings n;
  if (!node || node.IsNull()) return n;
  const YamlFields f(node, "noise");
  f.allowOnly({"contour_std", "seed", "model"});
  n.contour_std = f.number("contour_std", 0.0);
  const std::string model = f.text("model", "radial");
  if (model == "xy")
    n.model = NoiseModel::Xy;
  else if (model != "radial")
    throw ConfigError("noise.model: '" + model + "' is not radial or xy");
  if (n.contour_std < 0) throw ConfigError("noise.contour_std: must be >= 0 (m)");
  const int seed = f.integer("seed", 0);
  if (seed < 0) throw ConfigError("noise.seed: must be >= 0");
  n.seed = static_cast<unsigned long>(seed);
  return n;
}

void parseProbeImage(const YAML::Node& node, WorldConfig& world, ServoConfig& servo) {
  ProbeImageSettings& image = world.probe_image;
  SegmentationSettings& segmentation = servo.segmentation;
  placeBelowTheFace(image.geometry, image.geometry.width());
  if (!node || node.IsNull()) return;
  const YamlFields f(node, "probe_image");
  f.allowOnly({"width", "depth", "pixels", "origin", "seed", "frame_noise", "inside_echogenicity", "harmonics",
               "seed_point", "edge_px"});
  readGeometry(f, image.geometry);
  const int seed = f.integer("seed", 1);
  if (seed < 0) throw ConfigError("probe_image.seed: must be >= 0");
  image.bmode.seed = static_cast<std::uint64_t>(seed);
  image.bmode.frame_noise = f.number("frame_noise", image.bmode.frame_noise);
  image.bmode.inside_echogenicity = f.number("inside_echogenicity", image.bmode.inside_echogenicity);
  segmentation.snake.harmonics = f.integer("harmonics", segmentation.snake.harmonics);
  image.binary_edge_px = f.number("edge_px", 0.0);
  if (!(image.binary_edge_px >= 0.0 && image.binary_edge_px <= 16.0))
    throw ConfigError("probe_image.edge_px: expected 0 (hard edges) .. 16 pixels");
  if (f.has("edge_px") && world.imaging != ImagingMode::Binary)
    throw ConfigError("probe_image.edge_px: only for imaging: binary");
  if (f.has("seed_point")) {
    const auto p = f.numbers("seed_point", 2);
    segmentation.seed_point = Eigen::Vector2d(p[0], p[1]);
  }
  try {
    image.geometry.validate();
    image.bmode.validate();
    segmentation.snake.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("probe_image: ") + e.what());
  }
}

ContactSettings parseContact(const YAML::Node& node, const WorldConfig& world) {
  const YamlFields f(node, "contact");
  f.allowOnly({"plane", "stiffness", "damping", "face_width"});
  ContactSettings c;
  const YamlFields plane(f.node("plane"), "contact.plane");
  plane.allowOnly({"point", "normal"});
  const auto point = plane.numbers("point", 3), normal = plane.numbers("normal", 3);
  c.point = Eigen::Vector3d(point[0], point[1], point[2]);
  const Eigen::Vector3d n(normal[0], normal[1], normal[2]);
  if (!n.allFinite() || !(n.norm() > 1e-9)) throw ConfigError("contact.plane.normal: must be a non-zero direction");
  c.normal = n.normalized();  // a direction as written; unit from here on
  c.stiffness = f.number("stiffness");
  c.damping = f.number("damping", 0.0);
  // A linear probe's elements span the image width, unless the face is said to be narrower.
  const bool imaged = world.imaging != ImagingMode::Contour;
  c.face_width = f.number("face_width", imaged ? world.probe_image.geometry.width() : c.face_width);
  c.validate();
  return c;
}

ForceSensorSettings parseForceSensor(const YAML::Node& node) {
  ForceSensorSettings s;
  if (!node || node.IsNull()) return s;
  const YamlFields f(node, "force_sensor");
  f.allowOnly({"rate", "force_noise", "torque_noise", "bias", "force_range", "torque_range", "seed"});
  s.rate = f.number("rate", s.rate);
  s.force_noise = f.number("force_noise", s.force_noise);
  s.torque_noise = f.number("torque_noise", s.torque_noise);
  if (f.has("bias")) {
    const auto b = f.numbers("bias", 6);
    for (int i = 0; i < 6; ++i) s.bias[i] = b[static_cast<std::size_t>(i)];
  }
  s.force_range = f.number("force_range", s.force_range);
  s.torque_range = f.number("torque_range", s.torque_range);
  const int seed = f.integer("seed", 0);
  if (seed < 0) throw ConfigError("force_sensor.seed: must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  s.validate();
  return s;
}

VolumeSpec parseVolume(const YAML::Node& node, const std::filesystem::path& directory) {
  const YamlFields f(node, "volume");
  f.allowOnly({"file", "kind", "pose", "window", "generate"});
  if (!f.has("file") && !f.has("generate")) throw ConfigError("volume: give a file, a generate spec, or both");
  VolumeSpec out;
  if (f.has("generate")) out.generate = parseGenerator(f.node("generate"));
  if (f.has("file")) {
    const std::filesystem::path p(f.text("file"));
    out.file = p.is_absolute() ? p : directory / p;
  }
  if (f.has("kind")) {
    const std::string kind = f.text("kind");
    if (kind != "intensity" && kind != "labels")
      throw ConfigError("volume.kind: '" + kind + "' is not supported (use intensity or labels)");
    out.kind = kind == "labels" ? imaging::VolumeContent::Labels : imaging::VolumeContent::Intensity;
  }
  if (f.has("pose")) out.pose = Pose::fromVector(sixVector(f.node("pose"), "volume.pose"));
  if (f.has("window")) {
    if (out.kind && *out.kind != imaging::VolumeContent::Intensity)
      throw ConfigError("volume.window: only for kind: intensity");
    const auto w = f.numbers("window", 2);
    if (!(w[1] > w[0])) throw ConfigError("volume.window: expected [low, high] with high > low");
    out.window = Eigen::Vector2f(static_cast<float>(w[0]), static_cast<float>(w[1]));
  }
  return out;
}

}  // namespace sonoservo::config::detail
