#include "sonoservo/pipeline/pose_cache.hpp"

#include <stdexcept>

namespace sonoservo::pipeline {

PoseCache::PoseCache(std::size_t capacity) : capacity_(capacity) {
  if (capacity_ < 1) throw std::invalid_argument("pose cache: capacity must be >= 1");
}

void PoseCache::add(std::int64_t stamp_ns, const Pose& world_T_probe) {
  if (!world_T_probe.rotation.allFinite() || !world_T_probe.translation.allFinite())
    throw std::invalid_argument("pose cache: the pose is not finite");
  poses_[stamp_ns] = world_T_probe;
  while (poses_.size() > capacity_) poses_.erase(poses_.begin());
}

std::optional<Pose> PoseCache::exact(std::int64_t stamp_ns) const {
  const auto it = poses_.find(stamp_ns);
  if (it == poses_.end()) return std::nullopt;
  return it->second;
}

std::optional<Pose> PoseCache::interpolated(std::int64_t stamp_ns, std::int64_t max_gap_ns) const {
  const auto after = poses_.lower_bound(stamp_ns);
  if (after == poses_.end()) return std::nullopt;  // newer than every pose: no extrapolation
  if (after->first == stamp_ns) return after->second;
  if (after == poses_.begin()) return std::nullopt;
  const auto before = std::prev(after);
  if (after->first - before->first > max_gap_ns) return std::nullopt;
  const double t = static_cast<double>(stamp_ns - before->first) / static_cast<double>(after->first - before->first);
  const Pose& a = before->second;
  const Pose& b = after->second;
  Pose out;
  // Geodesic in SO(3): a's rotation times a fraction t of the relative rotation's θu.
  out.rotation = a.rotation * rotationFromVector(t * rotationToVector(a.rotation.transpose() * b.rotation));
  out.translation = (1.0 - t) * a.translation + t * b.translation;
  return out;
}

std::optional<std::int64_t> PoseCache::newestStamp() const {
  if (poses_.empty()) return std::nullopt;
  return poses_.rbegin()->first;
}

}  // namespace sonoservo::pipeline
