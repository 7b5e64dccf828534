#include "sonoservo/imaging/volume_generators.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo::imaging {
namespace {

Eigen::Vector3i voxelCount(const VolumeBox& box) {
  if (!(box.spacing > 0.0) || !std::isfinite(box.spacing))
    throw std::invalid_argument("volume box: spacing must be positive");
  const Eigen::Vector3d extent = box.max_corner - box.min_corner;
  if (!(extent.array() > 0.0).all())
    throw std::invalid_argument("volume box: max_corner must exceed min_corner on every axis");
  return (extent / box.spacing).array().floor().cast<int>() + 1;
}

}  // namespace

std::shared_ptr<ObjectField> makeEggField(const EggShape& egg) {
  if (!(egg.half_length > 0.0) || !(egg.radius > 0.0) || !(std::abs(egg.taper) < 1.0))
    throw std::invalid_argument("egg shape: half_length and radius must be positive and |taper| < 1");
  return std::make_shared<FunctionField>([egg](const Eigen::Vector3d& world_point) {
    const Eigen::Vector3d p = egg.world_T_egg.inverseTransform(world_point);
    const double u = p.x() / egg.half_length;
    if (std::abs(u) >= 1.0) return u * u - 1.0 + 1e-9;  // beyond the tips: outside
    const double local_radius = egg.radius * (1.0 + egg.taper * u);
    return u * u + (p.y() * p.y() + p.z() * p.z()) / (local_radius * local_radius) - 1.0;
  });
}

std::shared_ptr<ObjectField> makeAsymmetricField(const Eigen::Vector3d& centre) {
  struct Lobe {
    Eigen::Vector3d semi_axes;
    Pose pose;
  };
  auto at = [&centre](double x, double y, double z, double rx, double ry, double rz) {
    Vector6d v;
    v << centre.x() + x, centre.y() + y, centre.z() + z, rx, ry, rz;
    return Pose::fromVector(v);
  };
  const std::vector<Lobe> lobes = {
      {{0.011, 0.007, 0.009}, at(0, 0, 0, 0, 0, 0.2)},                    // body
      {{0.006, 0.005, 0.005}, at(0.009, -0.005, 0.003, 0.3, 0, 0)},       // bulge, up and right
      {{0.007, 0.0035, 0.004}, at(-0.007, 0.006, -0.002, 0, 0.4, -0.6)},  // tilted lower-left arm
  };
  return std::make_shared<FunctionField>([lobes](const Eigen::Vector3d& world_point) {
    double f = std::numeric_limits<double>::infinity();
    for (const auto& lobe : lobes) f = std::min(f, ellipsoidField(world_point, lobe.semi_axes, lobe.pose));
    return f;
  });
}

Volume makeLabelVolume(const ObjectField& field, const VolumeBox& box) {
  const Eigen::Vector3i n = voxelCount(box);
  Volume volume(n, Eigen::Vector3d::Constant(box.spacing), Pose{Eigen::Matrix3d::Identity(), box.min_corner});
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i)
        volume.at(i, j, k) = field.value(volume.voxelToWorld(Eigen::Vector3d(i, j, k))) < 0.0 ? 1.0F : 0.0F;
  volume.storedType = VoxelType::UInt8;
  volume.content = VolumeContent::Labels;
  return volume;
}

Volume makeEggVolume(const EggShape& egg, const VolumeBox& box, BModeParameters bmode) {
  const Eigen::Vector3i n = voxelCount(box);
  Volume volume(n, Eigen::Vector3d::Constant(box.spacing), Pose{Eigen::Matrix3d::Identity(), box.min_corner});
  // One B-scan per Z slice: a probe with identity orientation whose image covers the box's X-Y face.
  ImageGeometry slice;
  slice.width_px = n.x();
  slice.height_px = n.y();
  slice.spacing_x = slice.spacing_y = box.spacing;
  slice.origin = Eigen::Vector2d(box.min_corner.x(), 0.0);
  bmode.mask.block_px = 1;
  const BModeRenderer renderer(slice, bmode);
  const auto field = makeEggField(egg);
  for (int k = 0; k < n.z(); ++k) {
    // The probe frame's origin sits at depth 0 so that attenuation grows from the top of the box.
    const Pose world_T_probe{Eigen::Matrix3d::Identity(),
                             Eigen::Vector3d(0.0, box.min_corner.y(), box.min_corner.z() + k * box.spacing)};
    const cv::Mat image = renderer.render(*field, world_T_probe);
    for (int j = 0; j < n.y(); ++j) {
      const unsigned char* row = image.ptr<unsigned char>(j);
      for (int i = 0; i < n.x(); ++i) volume.at(i, j, k) = row[i];
    }
  }
  volume.storedType = VoxelType::UInt8;
  volume.content = VolumeContent::Intensity;
  return volume;
}

}  // namespace sonoservo::imaging
