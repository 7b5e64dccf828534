#include "sonoservo/hardware/simulated/world_imager.hpp"

#include <filesystem>

#include "sonoservo/config/config_error.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/hardware/simulated/bmode_imager.hpp"
#include "sonoservo/hardware/simulated/coupled_imager.hpp"
#include "sonoservo/hardware/simulated/moving_object_imager.hpp"
#include "sonoservo/hardware/simulated/volume_imager.hpp"
#include "sonoservo/imaging/phantom_field.hpp"
#include "sonoservo/imaging/volume_generators.hpp"
#include "sonoservo/imaging/volume_io.hpp"

namespace sonoservo::hardware::simulated {
namespace {

using config::ConfigError;
using config::VolumeGenerator;

imaging::Volume generate(const VolumeGenerator& spec) {
  if (spec.shape == VolumeGenerator::Shape::Egg) {
    imaging::BModeParameters speckle;
    speckle.seed = spec.seed;
    return imaging::makeEggVolume(imaging::EggShape{}, spec.box, speckle);
  }
  return imaging::makeLabelVolume(*imaging::makeAsymmetricField(), spec.box);
}

imaging::Volume loadOrGenerate(const config::VolumeSpec& spec, std::string& description) {
  if (!spec.file) {
    description = "generated " + config::volumeShapeName(spec.generate->shape) + " volume";
    return generate(*spec.generate);
  }
  const std::filesystem::path& path = *spec.file;
  description = "volume file '" + path.string() + "'";
  if (!std::filesystem::exists(path)) {
    if (!spec.generate)
      throw ConfigError(
          "volume.file: '" + path.string() +
          "' does not exist (write it with `sonoservo_volume egg|asymmetric FILE`, or add volume.generate)");
    imaging::Volume v = generate(*spec.generate);  // written once, then reused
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

// The imager of the world without the body's acoustic coupling.
std::unique_ptr<Imager> makeFreeImager(const config::WorldConfig& world, const std::optional<WorldVolume>& volume) {
  const bool binary = world.imaging == config::ImagingMode::Binary;
  const config::ProbeImageSettings& settings = world.probe_image;
  if (!volume) {
    auto field = std::make_shared<imaging::PhantomField>(
        std::shared_ptr<const phantom::Phantom>(&world.phantom, [](const phantom::Phantom*) {}));
    if (binary) {
      BinaryImagerOptions options;
      options.edge_px = settings.binary_edge_px;
      return std::make_unique<BinaryImager>(field, settings.geometry, options);
    }
    return std::make_unique<BModeImager>(field, settings.geometry, settings.bmode);
  }
  if (settings.binary_edge_px > 0.0)
    throw ConfigError("probe_image.edge_px: only for binary images of the phantom, not of a volume");
  VolumeImagerOptions options;
  options.bmode = settings.bmode;
  if (volume->kind == imaging::VolumeContent::Intensity) {
    if (binary)
      throw ConfigError("imaging: binary needs a label volume (volume.kind: labels), not an intensity volume");
    options.rendering = VolumeRendering::Intensity;
    options.window_low = volume->window_low;
    options.window_high = volume->window_high;
  } else {
    options.rendering = binary ? VolumeRendering::LabelsBinary : VolumeRendering::LabelsBMode;
  }
  return std::make_unique<VolumeImager>(volume->volume, settings.geometry, options);
}

}  // namespace

WorldVolume loadWorldVolume(const config::VolumeSpec& spec) {
  if (!spec.file && !spec.generate) throw ConfigError("volume: give a file, a generate spec, or both");
  WorldVolume out;
  imaging::Volume v = loadOrGenerate(spec, out.description);
  out.kind = spec.kind.value_or(v.content);
  if (spec.pose) v.setWorldTVolume(*spec.pose * v.worldTVolume());
  if (spec.window) {
    if (out.kind != imaging::VolumeContent::Intensity) throw ConfigError("volume.window: only for kind: intensity");
    out.window_low = spec.window->x();
    out.window_high = spec.window->y();
  }
  out.volume = std::make_shared<const imaging::Volume>(std::move(v));
  return out;
}

std::unique_ptr<Imager> makeWorldImager(const config::WorldConfig& world, const std::optional<WorldVolume>& volume,
                                        std::function<double()> clock) {
  std::unique_ptr<Imager> imager = makeFreeImager(world, volume);
  if (world.motion.moving()) {
    if (!clock)
      throw ConfigError("motion: this simulated probe has no world clock (a moving object is not supported here)");
    imager = std::make_unique<MovingObjectImager>(std::move(imager), world.motion, std::move(clock));
  }
  if (!world.contact) return imager;
  // What is not imaged: no echo (black) in B-mode, no object (the background) in binary images.
  const unsigned char silent =
      world.imaging == config::ImagingMode::Binary ? BinaryImagerOptions{}.background_level : 0;
  return std::make_unique<CoupledImager>(std::move(imager), *world.contact, silent);
}

std::unique_ptr<Imager> makeWorldImager(const config::WorldConfig& world, std::function<double()> clock) {
  return makeWorldImager(world,
                         world.volume ? std::optional<WorldVolume>(loadWorldVolume(*world.volume)) : std::nullopt,
                         std::move(clock));
}

}  // namespace sonoservo::hardware::simulated
