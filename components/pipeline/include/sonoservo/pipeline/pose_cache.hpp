#pragma once
// Probe poses keyed by stamp (like ROS message_filters::Cache): the normal estimators need the probe
// pose at the image's acquisition (odometry, METHOD 9.4), and an image and the robot's pose arrive
// on different streams at different rates. Bounded: the oldest pose goes first.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::pipeline {

class PoseCache {
 public:
  /// Throws std::invalid_argument when capacity < 1.
  explicit PoseCache(std::size_t capacity);

  /// A pose measured at `stamp_ns` (any order; a repeated stamp replaces the pose). Throws
  /// std::invalid_argument for a non-finite pose: nothing downstream may see it.
  void add(std::int64_t stamp_ns, const Pose& world_T_probe);
  /// The pose with exactly this stamp (a probe that stamps its images with the pose's stamp).
  std::optional<Pose> exact(std::int64_t stamp_ns) const;
  /// The pose at `stamp_ns` interpolated between the cached poses around it (linear in position,
  /// geodesic in rotation), when both exist and are at most `max_gap_ns` apart; never extrapolated.
  std::optional<Pose> interpolated(std::int64_t stamp_ns, std::int64_t max_gap_ns) const;

  std::size_t size() const { return poses_.size(); }
  std::optional<std::int64_t> newestStamp() const;

 private:
  std::size_t capacity_;
  std::map<std::int64_t, Pose> poses_;
};

}  // namespace sonoservo::pipeline
