#pragma once
// Shared by the volume fuzzers: what a loaded volume must satisfy, checked by touching it the way
// reslicing does (a size that does not match the data shows up as an ASan report here).
#include <cstdlib>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::fuzz {

inline void touchVolume(const imaging::Volume& volume) {
  const Eigen::Vector3i& n = volume.size();
  const std::size_t expected = static_cast<std::size_t>(n.x()) * n.y() * n.z();
  if (volume.voxelCount() != expected || expected > imaging::kMaxVolumeVoxels) std::abort();
  // The far corner and the centre, through the same trilinear path as the reslicer.
  volatile float sink = volume.at(n.x() - 1, n.y() - 1, n.z() - 1);
  sink = volume.sampleIndex((n.cast<double>() - Eigen::Vector3d::Ones()) * 0.5);
  sink = volume.sampleWorld(volume.voxelToWorld(Eigen::Vector3d(0.25, 0.5, 0.75)));
  (void)sink;
  for (int a = 0; a < 3; ++a)
    if (!(volume.spacing()[a] > 0.0) || !std::isfinite(volume.spacing()[a])) std::abort();
  if (!volume.worldTVolume().allFinite()) std::abort();
}

}  // namespace sonoservo::fuzz
