#pragma once
// A 3-D voxel volume placed in the world: intensity (a B-mode volume) or labels (binary objects).
// Voxel (i, j, k) has its centre at world_T_volume * (i*sx, j*sy, k*sz), metres, as in ITK:
// the pose holds the file's origin (translation) and direction matrix (rotation).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::imaging {

/// Voxel type as stored in a file. In memory every volume holds float values.
enum class VoxelType { UInt8, UInt16, Float32 };
std::string toString(VoxelType type);

/// What the values mean: echo intensity (0..255 for B-mode) or object labels (0 outside, >0 inside).
enum class VolumeContent { Intensity, Labels };

/// Largest volume the project allocates: 2^29 voxels (2 GiB of float values in memory, e.g.
/// 812^3). Sizes come from files and messages, so every product is overflow-checked against it
/// before anything is allocated.
inline constexpr std::size_t kMaxVolumeVoxels = std::size_t{1} << 29;

/// size.x * size.y * size.z. Throws std::invalid_argument naming the problem for a non-positive
/// axis or a product above kMaxVolumeVoxels (checked without overflow).
std::size_t checkedVoxelCount(const Eigen::Vector3i& size);

class Volume {
 public:
  Volume() = default;
  /// Allocates size.x * size.y * size.z voxels set to `fill`. Throws std::invalid_argument on a
  /// non-positive size or spacing, or more than kMaxVolumeVoxels voxels.
  Volume(const Eigen::Vector3i& size, const Eigen::Vector3d& spacing, const Pose& world_T_volume = {},
         float fill = 0.0F);

  const Eigen::Vector3i& size() const { return size_; }
  const Eigen::Vector3d& spacing() const { return spacing_; }
  const Pose& worldTVolume() const { return world_T_volume_; }
  void setWorldTVolume(const Pose& world_T_volume);
  std::size_t voxelCount() const { return data_.size(); }
  bool empty() const { return data_.empty(); }

  /// x runs fastest: index = i + nx * (j + ny * k).
  float& at(int i, int j, int k) { return data_[linearIndex(i, j, k)]; }
  float at(int i, int j, int k) const { return data_[linearIndex(i, j, k)]; }
  std::vector<float>& data() { return data_; }
  const std::vector<float>& data() const { return data_; }

  /// World position of a voxel centre.
  Eigen::Vector3d voxelToWorld(const Eigen::Vector3d& index) const;
  /// Continuous voxel index of a world point.
  Eigen::Vector3d worldToVoxel(const Eigen::Vector3d& world_point) const;

  /// Trilinear value at a continuous voxel index; `outside` beyond the outermost voxel centres.
  float sampleIndex(const Eigen::Vector3d& index, float outside = 0.0F) const;
  /// Trilinear value at a world point.
  float sampleWorld(const Eigen::Vector3d& world_point, float outside = 0.0F) const {
    return sampleIndex(worldToVoxel(world_point), outside);
  }

  VoxelType storedType = VoxelType::UInt8;  ///< type used when saved; set by the loader
  VolumeContent content = VolumeContent::Intensity;

 private:
  std::size_t linearIndex(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(size_.x()) *
                                             (static_cast<std::size_t>(j) + static_cast<std::size_t>(size_.y()) * k);
  }

  Eigen::Vector3i size_ = Eigen::Vector3i::Zero();
  Eigen::Vector3d spacing_ = Eigen::Vector3d::Ones();
  Pose world_T_volume_;
  std::vector<float> data_;
};

}  // namespace sonoservo::imaging
