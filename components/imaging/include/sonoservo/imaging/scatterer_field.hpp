#pragma once
// Tissue scatterers fixed in the world: a 3-D lattice of random amplitudes (a seeded table looked up
// by a spatial hash of the lattice node), trilinearly interpolated. Because the amplitude depends only on
// the world position, speckle moves with the tissue when the probe moves, in plane and out of plane.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sonoservo::imaging {

class ScattererField {
 public:
  /// lattice_spacing in metres (> 0, finite). Throws std::invalid_argument otherwise.
  ScattererField(double lattice_spacing, std::uint64_t seed);

  /// Zero-mean amplitude in [-1, 1] at a world point.
  float amplitude(const Eigen::Vector3d& world_point) const;
  /// Amplitudes at start + i * step, i = 0..count-1 (one image row). Reuses the 8 node values
  /// while consecutive points stay in one lattice cell, which is most of them.
  void sampleLine(const Eigen::Vector3d& start, const Eigen::Vector3d& step, int count, float* out) const;

  double latticeSpacing() const { return spacing_; }

 private:
  float node(std::int64_t i, std::int64_t j, std::int64_t k) const;
  static constexpr std::size_t kTableSize = 1U << 18;
  double spacing_;
  std::uint64_t seed_;
  std::vector<float> amplitudes_;
};

}  // namespace sonoservo::imaging
