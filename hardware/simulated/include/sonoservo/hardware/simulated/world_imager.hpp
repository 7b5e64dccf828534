#pragma once
// The simulated probe's imager for a scenario's world: B-mode or binary images of the phantom, or
// a voxel volume resliced (intensity volume as is, label volume as B-mode or binary). Loading the
// volume (or generating it) is the device's job, not the parser's: it happens here, once.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "sonoservo/config/world_config.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"
#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::hardware::simulated {

/// A scenario's `volume:` loaded: the voxels, what they hold, the grey window.
struct WorldVolume {
  std::shared_ptr<const imaging::Volume> volume;
  imaging::VolumeContent kind = imaging::VolumeContent::Intensity;
  float window_low = 0.0F, window_high = 255.0F;  ///< intensity grey window
  std::string description;                        ///< for messages: the file, or the generator
};

/// Loads `spec.file`, or generates `spec.generate` (and writes it to `file` when that is set and
/// does not exist yet), then applies kind, pose and window. Throws config::ConfigError naming the
/// key, or the file and its problem (bad header, truncated data, ...).
WorldVolume loadWorldVolume(const config::VolumeSpec& spec);

/// The imager of `world` (imaging: bmode or binary); with `contact:`, it images only where the
/// probe couples to the body (coupled_imager.hpp). `world` must outlive the imager (the phantom
/// is referenced, not copied). Throws config::ConfigError for combinations the volume rules out
/// (binary images of an intensity volume, edge_px on a volume).
/// With `world.motion`, the object moves under the skin (moving_object_imager.hpp) and `clock`
/// gives the world time (s) of each image; a moving world without a clock is a ConfigError.
std::unique_ptr<Imager> makeWorldImager(const config::WorldConfig& world, const std::optional<WorldVolume>& volume,
                                        std::function<double()> clock = {});

/// The frame index of the k-th image taken to capture a target (the desired image): apart from
/// the loop's frames, so that its per-frame noise differs from theirs. The simulated loop and the
/// graph's mission number them alike, so they capture the same s*.
constexpr std::uint64_t captureFrameIndex(std::uint64_t k) { return (std::uint64_t{1} << 40) + k; }

/// Both: loads world.volume when there is one.
std::unique_ptr<Imager> makeWorldImager(const config::WorldConfig& world, std::function<double()> clock = {});

}  // namespace sonoservo::hardware::simulated
