#pragma once
// A campaign (`sonoservo campaign FILE`): many runs of one scenario in the simulated loop from
// seeded random starts, to say how often the servo succeeds from a start nobody picked.
// Error policy: a bad file throws config::ConfigError naming the key.
//
//   scenario: ../../bringup/scenarios/ellipsoid_curved_line.yaml   # relative to this file
//   runs: 200
//   seed: 7
//   start:
//     around: target            # target (the first target's pose, default) | start (the scenario's)
//     position: 0.01            # m: each coordinate of the offset uniform in [-position, position]
//     rotation: 0.26            # rad: a uniform random axis, the angle uniform in [0, rotation]
//   noise: {contour_std: [0, 1.0e-4]}   # optional: m, uniform in the range, a fresh seed per run
//   success: {position: 1.0e-3, rotation: 0.01}   # m, rad: the end pose against the target's
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace sonoservo::campaign {

struct CampaignSpec {
  std::string scenario;  ///< path of the base scenario (resolved against the campaign file's folder)
  int runs = 100;        ///< [1, 100000]
  std::uint64_t seed = 1;
  enum class Around { Target, Start };
  Around around = Around::Target;
  double position = 0.0;                                ///< m, half-range per coordinate
  double rotation = 0.0;                                ///< rad, largest angle
  std::optional<std::pair<double, double>> contourStd;  ///< m, [low, high]
  double successPosition = 1e-3;                        ///< m
  double successRotation = 1e-2;                        ///< rad
  /// Throws config::ConfigError naming the bad value.
  void validate() const;
};

/// Reads and validates a campaign file.
CampaignSpec loadCampaignFile(const std::string& path);

}  // namespace sonoservo::campaign
