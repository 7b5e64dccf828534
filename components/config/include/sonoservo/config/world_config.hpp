#pragma once
// What a scenario says about the simulated world: the object, the probe's start pose, how images
// form (image physics and geometry, a voxel volume), contour noise. Only simulated devices read it
// (the simulated probe and robot, the exact slicer, the judges of the results): a component for a
// real device needs none of it. Lengths in m, angles in rad.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/object_motion.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/imaging/bmode_model.hpp"
#include "sonoservo/imaging/volume.hpp"
#include "sonoservo/imaging/volume_generators.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::config {

/// How the simulated probe sees the object (`imaging:`): exact sections from the slicer, B-mode
/// images, or binary images.
enum class ImagingMode { Contour, BMode, Binary };

/// Which coordinates the contour noise perturbs (`noise.model`).
enum class NoiseModel {
  Radial,  ///< the polar radius about the centroid; a draw that self-intersects is redrawn (project)
  Xy,      ///< x and y of each point independently, never redrawn (the thesis's simulations)
};

struct NoiseSettings {
  double contour_std = 0.0;  ///< m, white Gaussian (SCENARIOS: sigma = "amplitude"); per coordinate with Xy
  unsigned long seed = 0;
  NoiseModel model = NoiseModel::Radial;
};

/// The simulated probe's image (`probe_image:` keys of image physics and geometry).
struct ProbeImageSettings {
  ImageGeometry geometry;          ///< default 640 x 480 px of 0.1 mm, x in [-width/2, width/2], y in [0, depth]
  imaging::BModeParameters bmode;  ///< speckle seed, frame noise, echogenicity
  /// `edge_px`: width of the edge ramp of binary images of a phantom (0: hard edges, as the thesis).
  double binary_edge_px = 0.0;
};

/// `volume.generate:`, a built-in volume (written to `file` when that does not exist yet).
struct VolumeGenerator {
  enum class Shape { Egg, Asymmetric };
  Shape shape = Shape::Egg;
  imaging::VolumeBox box;
  std::uint64_t seed = 1;  ///< speckle (egg only)
};

/// `volume:`, a voxel volume as the image source, as parsed (loaded by the simulated probe).
struct VolumeSpec {
  std::optional<std::filesystem::path> file;   ///< resolved against the scenario file's folder
  std::optional<VolumeGenerator> generate;     ///< at least one of file and generate is set
  std::optional<imaging::VolumeContent> kind;  ///< unset: as the file says
  std::optional<Pose> pose;                    ///< world_T_volume correction, applied after the file's
  std::optional<Eigen::Vector2f> window;       ///< intensity grey window [low, high]
};

/// `contact:`, the body the probe touches: the skin is a plane, the tissue (elastic, a bed of
/// springs and dampers under the transducer face) lies on the side opposite its outward normal.
/// The contact model is hardware::simulated::ContactModel.
struct ContactSettings {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     ///< m, a point of the skin plane (world frame)
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitY();  ///< outward normal of the skin (world frame), unit
  double stiffness = 1000.0;                           ///< N/m, force per metre of penetration of the whole face
  double damping = 0.0;                                ///< N s/m, force per m/s of penetration rate
  /// m, width of the transducer face (the probe frame's X segment [-w/2, w/2] at y = 0): the
  /// image width for imaged modes unless given, 0.04 m for exact sections.
  double face_width = 0.04;
  /// Throws ConfigError naming the key (contact.normal not a direction, stiffness <= 0, ...).
  void validate() const;
};

/// `force_sensor:`, the simulated force/torque sensor between flange and probe (only with
/// `contact:`). A sample is truth + bias + white Gaussian noise, each axis clamped to its range.
struct ForceSensorSettings {
  double rate = 1000.0;              ///< Hz, samples per second (the robot rate)
  double force_noise = 0.05;         ///< N, standard deviation per force axis
  double torque_noise = 0.002;       ///< N m, per torque axis
  Vector6d bias = Vector6d::Zero();  ///< (fx, fy, fz, tx, ty, tz), N and N m, added to every sample
  double force_range = 100.0;        ///< N, each force axis saturates at +-range
  double torque_range = 10.0;        ///< N m
  std::uint64_t seed = 0;            ///< of the noise (sample k's noise depends on seed and k only)
  /// Throws ConfigError naming the key (negative noise, non-positive range or rate, ...).
  void validate() const;
};

struct WorldConfig {
  phantom::Phantom phantom;  ///< the analytic object; empty when a volume is the only truth
  std::optional<VolumeSpec> volume;
  Pose start_pose;  ///< world_T_probe at the start
  ImagingMode imaging = ImagingMode::Contour;
  ProbeImageSettings probe_image;
  NoiseSettings noise;
  int contour_points = 400;  ///< points per exact section (the slicer)
  /// `hand_eye.flange_T_probe`: the true transform from the robot's flange to the probe frame.
  Pose flange_T_probe;
  std::optional<ContactSettings> contact;  ///< none: the probe floats in space and always images
  ForceSensorSettings force_sensor;        ///< used only with contact
  /// `motion:`, the object's (phantom's and volume's) motion; the skin plane of `contact` stays
  /// where it is (the organ moves under it). Targets refer to the object at rest.
  ObjectMotion motion;

  bool hasPhantom() const { return !phantom.empty(); }
};

std::string imagingModeName(ImagingMode mode);
std::string volumeShapeName(VolumeGenerator::Shape shape);

}  // namespace sonoservo::config
