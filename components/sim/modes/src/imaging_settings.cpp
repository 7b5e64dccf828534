#include "imaging_settings.hpp"

#include <filesystem>

#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/hardware/simulated/bmode_imager.hpp"
#include "sonoservo/hardware/simulated/volume_imager.hpp"
#include "sonoservo/imaging/phantom_field.hpp"
#include "sonoservo/imaging/volume_generators.hpp"
#include "sonoservo/imaging/volume_io.hpp"
#include "sonoservo/sim/yaml_fields.hpp"

namespace sonoservo::imaging_sim {
namespace {

using sim::ConfigError;

void readGeometry(const sim::YamlFields& f, ImageGeometry& g) {
  if (f.has("pixels")) {
    const auto px = f.numbers("pixels", 2);
    g.width_px = static_cast<int>(px[0]);
    g.height_px = static_cast<int>(px[1]);
  }
  const double width = f.number("width", g.width()), depth = f.number("depth", g.depth());
  if (g.width_px < 16 || g.height_px < 16) throw ConfigError("probe_image.pixels: at least 16 x 16");
  if (!(width > 0) || !(depth > 0)) throw ConfigError("probe_image.width/depth: must be positive (m)");
  g.spacing_x = width / g.width_px;
  g.spacing_y = depth / g.height_px;
  g.origin = {-width / 2, -depth / 2};
  if (f.has("origin")) {
    const auto o = f.numbers("origin", 2);
    g.origin = {o[0], o[1]};
  }
}

std::filesystem::path resolved(const sim::Scenario& s, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? p : std::filesystem::path(s.directory) / p;
}

// `generate: {shape: egg | asymmetric, spacing: m, seed: n}`: the generators of sonoservo_volume.
// Parsed (and so validated) whether or not it is needed, generated only when it is.
struct GeneratorSpec {
  std::string shape;
  imaging::VolumeBox box;
  imaging::BModeParameters bmode;
};

GeneratorSpec generatorFromYaml(const YAML::Node& node) {
  const sim::YamlFields g(node, "volume.generate");
  g.allowOnly({"shape", "spacing", "seed"});
  GeneratorSpec spec;
  spec.shape = g.text("shape");
  if (spec.shape != "egg" && spec.shape != "asymmetric")
    throw ConfigError("volume.generate.shape: '" + spec.shape + "' is not a generator (use egg or asymmetric)");
  spec.box.spacing = g.number("spacing", spec.box.spacing);
  if (!(spec.box.spacing >= 0.05e-3 && spec.box.spacing <= 2e-3))
    throw ConfigError("volume.generate.spacing: expected 5e-5 .. 2e-3 m");
  if (g.has("seed") && spec.shape != "egg") throw ConfigError("volume.generate.seed: only for shape: egg (speckle)");
  const int seed = g.integer("seed", 1);
  if (seed < 0) throw ConfigError("volume.generate.seed: must be >= 0");
  spec.bmode.seed = static_cast<std::uint64_t>(seed);
  return spec;
}

imaging::Volume generate(const GeneratorSpec& spec) {
  if (spec.shape == "egg") return imaging::makeEggVolume(imaging::EggShape{}, spec.box, spec.bmode);
  return imaging::makeLabelVolume(*imaging::makeAsymmetricField(), spec.box);
}

imaging::Volume loadOrGenerate(const sim::Scenario& s, const sim::YamlFields& f, std::string& description) {
  const std::optional<GeneratorSpec> generator =
      f.has("generate") ? std::optional<GeneratorSpec>(generatorFromYaml(f.node("generate"))) : std::nullopt;
  if (!f.has("file")) {
    description = "generated " + generator->shape + " volume";
    return generate(*generator);
  }
  const std::filesystem::path path = resolved(s, f.text("file"));
  description = "volume file '" + path.string() + "'";
  if (!std::filesystem::exists(path)) {
    if (!generator)
      throw ConfigError(
          "volume.file: '" + path.string() +
          "' does not exist (write it with `sonoservo_volume egg|asymmetric FILE`, or add volume.generate)");
    imaging::Volume v = generate(*generator);  // written once, then reused
    try {
      if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
      imaging::saveVolume(v, path.string());
    } catch (const std::exception& e) {
      throw ConfigError("volume.file: cannot write the generated volume: " + std::string(e.what()));
    }
    return v;
  }
  try {
    return imaging::loadVolume(path.string());
  } catch (const std::exception& e) {  // VolumeFormatError: bad header, truncated data, type, ...
    throw ConfigError("volume.file: " + std::string(e.what()));
  }
}

}  // namespace

ImagingSettings imagingSettingsFromYaml(const sim::Scenario& s) {
  ImagingSettings out;
  out.snake.output_points = s.contour_points;
  out.geometry.origin = {-out.geometry.width() / 2, -out.geometry.depth() / 2};
  if (!s.probe_image || s.probe_image.IsNull()) return out;
  const sim::YamlFields f(s.probe_image, "probe_image");
  f.allowOnly({"width", "depth", "pixels", "origin", "seed", "frame_noise", "inside_echogenicity", "harmonics",
               "seed_point", "edge_px"});
  readGeometry(f, out.geometry);
  const int seed = f.integer("seed", 1);
  if (seed < 0) throw ConfigError("probe_image.seed: must be >= 0");
  out.bmode.seed = static_cast<std::uint64_t>(seed);
  out.bmode.frame_noise = f.number("frame_noise", out.bmode.frame_noise);
  out.bmode.inside_echogenicity = f.number("inside_echogenicity", out.bmode.inside_echogenicity);
  out.snake.harmonics = f.integer("harmonics", out.snake.harmonics);
  out.binary_edge_px = f.number("edge_px", 0.0);
  if (!(out.binary_edge_px >= 0.0 && out.binary_edge_px <= 16.0))
    throw ConfigError("probe_image.edge_px: expected 0 (hard edges) .. 16 pixels");
  if (f.has("edge_px") && s.imaging != "binary") throw ConfigError("probe_image.edge_px: only for imaging: binary");
  if (f.has("seed_point")) {
    const auto p = f.numbers("seed_point", 2);
    out.seed_point = Eigen::Vector2d(p[0], p[1]);
  }
  try {
    out.geometry.validate();
    out.bmode.validate();
    out.snake.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("probe_image: ") + e.what());
  }
  return out;
}

std::optional<VolumeSource> volumeSourceFromYaml(const sim::Scenario& s) {
  if (!s.volume || s.volume.IsNull()) return std::nullopt;
  const sim::YamlFields f(s.volume, "volume");
  f.allowOnly({"file", "kind", "pose", "window", "generate"});
  if (!f.has("file") && !f.has("generate")) throw ConfigError("volume: give a file, a generate spec, or both");
  VolumeSource out;
  imaging::Volume v = loadOrGenerate(s, f, out.description);
  const std::string kind = f.text("kind", v.content == imaging::VolumeContent::Labels ? "labels" : "intensity");
  if (kind != "intensity" && kind != "labels")
    throw ConfigError("volume.kind: '" + kind + "' is not supported (use intensity or labels)");
  out.kind = kind == "labels" ? imaging::VolumeContent::Labels : imaging::VolumeContent::Intensity;
  if (f.has("pose"))
    v.setWorldTVolume(Pose::fromVector(sim::sixVector(f.node("pose"), "volume.pose")) * v.worldTVolume());
  if (f.has("window")) {
    if (out.kind != imaging::VolumeContent::Intensity) throw ConfigError("volume.window: only for kind: intensity");
    const auto w = f.numbers("window", 2);
    if (!(w[1] > w[0])) throw ConfigError("volume.window: expected [low, high] with high > low");
    out.window_low = static_cast<float>(w[0]);
    out.window_high = static_cast<float>(w[1]);
  }
  out.volume = std::make_shared<const imaging::Volume>(std::move(v));
  return out;
}

std::unique_ptr<hardware::simulated::Imager> makeScenarioImager(const sim::Scenario& s, const ImagingSettings& settings,
                                                                const std::optional<VolumeSource>& volume) {
  const bool binary = s.imaging == "binary";
  if (!volume) {
    auto field = std::make_shared<imaging::PhantomField>(
        std::shared_ptr<const phantom::Phantom>(&s.phantom, [](const phantom::Phantom*) {}));
    if (binary) {
      hardware::simulated::BinaryImagerOptions options;
      options.edge_px = settings.binary_edge_px;
      return std::make_unique<hardware::simulated::BinaryImager>(field, settings.geometry, options);
    }
    return std::make_unique<hardware::simulated::BModeImager>(field, settings.geometry, settings.bmode);
  }
  if (settings.binary_edge_px > 0.0)
    throw ConfigError("probe_image.edge_px: only for binary images of the phantom, not of a volume");
  hardware::simulated::VolumeImagerOptions options;
  options.bmode = settings.bmode;
  if (volume->kind == imaging::VolumeContent::Intensity) {
    if (binary)
      throw ConfigError("imaging: binary needs a label volume (volume.kind: labels), not an intensity volume");
    options.rendering = hardware::simulated::VolumeRendering::Intensity;
    options.window_low = volume->window_low;
    options.window_high = volume->window_high;
  } else {
    options.rendering =
        binary ? hardware::simulated::VolumeRendering::LabelsBinary : hardware::simulated::VolumeRendering::LabelsBMode;
  }
  return std::make_unique<hardware::simulated::VolumeImager>(volume->volume, settings.geometry, options);
}

}  // namespace sonoservo::imaging_sim
