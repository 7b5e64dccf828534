#include "sonoservo/imaging/volume.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo::imaging {

std::string toString(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return "uint8";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Float32: return "float32";
  }
  return "unknown";
}

std::size_t checkedVoxelCount(const Eigen::Vector3i& size) {
  std::size_t count = 1;
  for (int a = 0; a < 3; ++a) {
    if (size[a] <= 0) throw std::invalid_argument("volume: size along axis " + std::to_string(a) + " must be positive");
    const auto n = static_cast<std::size_t>(size[a]);
    // count * n > limit, tested as a division so that the product never overflows.
    if (count > kMaxVolumeVoxels / n)
      throw std::invalid_argument("volume: " + std::to_string(size.x()) + " x " + std::to_string(size.y()) + " x " +
                                  std::to_string(size.z()) + " voxels exceed the limit of " +
                                  std::to_string(kMaxVolumeVoxels) + " voxels");
    count *= n;
  }
  return count;
}

Volume::Volume(const Eigen::Vector3i& size, const Eigen::Vector3d& spacing, const Pose& world_T_volume, float fill)
    : size_(size), spacing_(spacing) {
  const std::size_t count = checkedVoxelCount(size);
  for (int a = 0; a < 3; ++a) {
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
      throw std::invalid_argument("volume: spacing along axis " + std::to_string(a) + " must be positive and finite");
  }
  setWorldTVolume(world_T_volume);
  data_.assign(count, fill);
}

void Volume::setWorldTVolume(const Pose& world_T_volume) {
  if (!world_T_volume.allFinite()) throw std::invalid_argument("volume: pose is not finite");
  world_T_volume_ = world_T_volume;
}

Eigen::Vector3d Volume::voxelToWorld(const Eigen::Vector3d& index) const {
  return world_T_volume_.transform(index.cwiseProduct(spacing_));
}

Eigen::Vector3d Volume::worldToVoxel(const Eigen::Vector3d& world_point) const {
  return world_T_volume_.inverseTransform(world_point).cwiseQuotient(spacing_);
}

float Volume::sampleIndex(const Eigen::Vector3d& index, float outside) const {
  // Points exactly on the last voxel centre belong to the volume: clamp the cell, keep the weight.
  const double x = index.x(), y = index.y(), z = index.z();
  if (!(x >= 0.0 && y >= 0.0 && z >= 0.0 && x <= size_.x() - 1 && y <= size_.y() - 1 && z <= size_.z() - 1))
    return outside;
  const int i = std::min(static_cast<int>(x), std::max(size_.x() - 2, 0));
  const int j = std::min(static_cast<int>(y), std::max(size_.y() - 2, 0));
  const int k = std::min(static_cast<int>(z), std::max(size_.z() - 2, 0));
  const float fx = static_cast<float>(x - i), fy = static_cast<float>(y - j), fz = static_cast<float>(z - k);
  const int i1 = std::min(i + 1, size_.x() - 1), j1 = std::min(j + 1, size_.y() - 1),
            k1 = std::min(k + 1, size_.z() - 1);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float c00 = lerp(at(i, j, k), at(i1, j, k), fx);
  const float c10 = lerp(at(i, j1, k), at(i1, j1, k), fx);
  const float c01 = lerp(at(i, j, k1), at(i1, j, k1), fx);
  const float c11 = lerp(at(i, j1, k1), at(i1, j1, k1), fx);
  return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
}

}  // namespace sonoservo::imaging
