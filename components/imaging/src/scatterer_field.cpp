#include "sonoservo/imaging/scatterer_field.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo::imaging {
namespace {

/// splitmix64 finaliser: a cheap, well-mixed 64-bit hash.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// floor() without the libm call that baseline x86-64 (no SSE4.1 roundsd) makes for std::floor.
inline std::int64_t floorToInt(double x) {
  const auto i = static_cast<std::int64_t>(x);
  return x < static_cast<double>(i) ? i - 1 : i;
}

}  // namespace

ScattererField::ScattererField(double lattice_spacing, std::uint64_t seed)
    : spacing_(lattice_spacing), seed_(mix(seed)), amplitudes_(kTableSize) {
  if (!(lattice_spacing > 0.0) || !std::isfinite(lattice_spacing))
    throw std::invalid_argument("ScattererField: lattice_spacing must be positive and finite");
  // Node amplitudes come from a seeded table indexed by a spatial hash of the node: as random as a
  // full hash per node (no periodicity, collisions land at unrelated places) but far cheaper.
  for (std::size_t n = 0; n < kTableSize; ++n)
    amplitudes_[n] = static_cast<float>(static_cast<double>(mix(seed_ + n) >> 40) * (2.0 / 16777216.0) - 1.0);
}

float ScattererField::node(std::int64_t i, std::int64_t j, std::int64_t k) const {
  const std::uint64_t h = (static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ULL) ^
                          (static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4FULL) ^
                          (static_cast<std::uint64_t>(k) * 0x165667B19E3779F9ULL);
  return amplitudes_[(h ^ (h >> 29)) & (kTableSize - 1)];
}

float ScattererField::amplitude(const Eigen::Vector3d& world_point) const {
  float value = 0.0F;
  sampleLine(world_point, Eigen::Vector3d::Zero(), 1, &value);
  return value;
}

void ScattererField::sampleLine(const Eigen::Vector3d& start, const Eigen::Vector3d& step, int count,
                                float* out) const {
  const Eigen::Vector3d s = start / spacing_, d = step / spacing_;
  std::int64_t ci = INT64_MIN, cj = 0, ck = 0;
  float n[8] = {};
  for (int t = 0; t < count; ++t) {
    const double x = s.x() + t * d.x(), y = s.y() + t * d.y(), z = s.z() + t * d.z();
    const std::int64_t i = floorToInt(x), j = floorToInt(y), k = floorToInt(z);
    const double fx = static_cast<double>(i), fy = static_cast<double>(j), fz = static_cast<double>(k);
    if (i != ci || j != cj || k != ck) {
      if (i == ci + 1 && j == cj && k == ck) {  // one cell along x: reuse the shared face
        n[0] = n[1], n[2] = n[3], n[4] = n[5], n[6] = n[7];
        n[1] = node(i + 1, j, k), n[3] = node(i + 1, j + 1, k), n[5] = node(i + 1, j, k + 1),
        n[7] = node(i + 1, j + 1, k + 1);
      } else {
        for (int c = 0; c < 8; ++c) n[c] = node(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
      }
      ci = i, cj = j, ck = k;
    }
    const auto u = static_cast<float>(x - fx), v = static_cast<float>(y - fy), w = static_cast<float>(z - fz);
    const float a = n[0] + (n[1] - n[0]) * u, b = n[2] + (n[3] - n[2]) * u;
    const float c = n[4] + (n[5] - n[4]) * u, e = n[6] + (n[7] - n[6]) * u;
    const float near = a + (b - a) * v, far = c + (e - c) * v;
    out[t] = near + (far - near) * w;
  }
}

}  // namespace sonoservo::imaging
