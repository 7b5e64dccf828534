#pragma once
// Synthetic stand-ins for the thesis's two realistic phantoms (METHOD 10.2, SCENARIOS 3 and 4):
//  * an egg-shaped hypoechoic object inside a speckled phantom, as an intensity volume built like
//    the thesis's: a stack of B-scans taken while translating the probe along its Z axis;
//  * an asymmetric object (union of ellipsoids) as a 0/1 label volume.
// The analytic fields are exposed too, so tests and scenarios have the exact ground truth.
#include <memory>

#include "sonoservo/imaging/bmode_model.hpp"
#include "sonoservo/imaging/object_field.hpp"
#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::imaging {

struct EggShape {
  Pose world_T_egg = Pose::fromVector(Vector6d((Vector6d() << 0, 0.025, 0, 0, 0, 0.3).finished()));
  double half_length = 0.012;  ///< m, semi-axis along the egg's X
  double radius = 0.008;       ///< m, largest cross-section radius scale
  double taper = 0.25;         ///< |taper| < 1: how much fatter the +X end is than the -X end
};
/// F = x^2/a^2 + (y^2 + z^2) / (b (1 + taper x / a))^2 - 1 in the egg frame.
std::shared_ptr<ObjectField> makeEggField(const EggShape& egg = {});

/// Asymmetric object: three ellipsoids (semi-axes a few mm) around `centre`, no symmetry plane.
std::shared_ptr<ObjectField> makeAsymmetricField(const Eigen::Vector3d& centre = Eigen::Vector3d(0, 0.025, 0));

/// World box sampled by a generated volume (voxel centres from min_corner to about max_corner).
struct VolumeBox {
  Eigen::Vector3d min_corner{-0.025, 0.005, -0.02};
  Eigen::Vector3d max_corner{0.025, 0.045, 0.02};
  double spacing = 0.2e-3;  ///< m, isotropic voxel size
};

/// Intensity volume (uint8) of the egg in speckled tissue; slices are B-scans of `bmode` taken at
/// constant Z, identity orientation, like the thesis's recorded stack.
Volume makeEggVolume(const EggShape& egg = {}, const VolumeBox& box = {}, BModeParameters bmode = {});
/// Label volume (uint8, 1 inside, 0 outside) of any field, voxel-centre sampling.
Volume makeLabelVolume(const ObjectField& field, const VolumeBox& box = {});

}  // namespace sonoservo::imaging
