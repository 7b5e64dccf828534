// What each shipped scenario must reproduce when run through `sonoservo sim`: the figures docs/results.md
// states, with bounds derived from the measured values (stated per entry).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace sonoservo::testing {

/// RMS of one feature's error over the last rows of a target in trace.csv (a noise floor).
struct FloorBound {
  std::string feature;  ///< xg, yg, alpha, ...
  double maxRms = 0;    ///< m or rad
};

/// Bounds on one target's entry of summary.json (and its rows of trace.csv).
struct TargetBounds {
  int minIterations = 0;        ///< inclusive
  int maxIterations = 1 << 30;  ///< inclusive
  bool converged = true;
  double maxFeatureErrorNorm = 0;               ///< |s − s*| at the end
  std::optional<double> minFeatureErrorNorm;    ///< runs that must not converge (the thesis's failures)
  std::optional<double> maxPositionError;       ///< m, reached vs capture pose
  std::optional<double> maxRotationError;       ///< rad
  std::optional<double> minPositionError;       ///< m: the symmetric ellipsoid's non-unique pose
  std::optional<double> maxNormalErrorMeanDeg;  ///< model-free runs with a known truth
  std::optional<double> minNormalErrorMeanDeg;
  std::optional<double> maxCentroidError;              ///< m, hypot of the final xg, yg errors
  std::optional<std::pair<double, double>> forceMean;  ///< N, [min, max] of force_mean (force control)
  std::optional<double> maxForceRmsError;              ///< N
  std::optional<double> maxForce;                      ///< N, the target's max_force
  std::optional<double> maxTrackingErrorRms;           ///< moving objects: tracking_error_rms
  /// Over the target's servo rows of trace.csv, [min, max]: the largest |v| (m/s) and |w| (rad/s),
  /// and the RMS of the frame-to-frame change of w (rad/s), the thesis's transients and shaking.
  std::optional<std::pair<double, double>> peakLinearSpeed, peakAngularSpeed, angularJerkRms;
  int floorRows = 0;  ///< last rows of the target the floors are taken over
  std::vector<FloorBound> floors;
};

struct ScenarioExpectation {
  std::string name;  ///< file name in bringup/scenarios without .yaml
  bool ok = true;    ///< summary.json "ok" (exit status 0)
  std::vector<TargetBounds> targets;
  /// Centroid error of the first trace row (the start), for runs that state it (m): [min, max].
  std::optional<std::pair<double, double>> startCentroidError;
  std::string measured;  ///< where the figures come from, measured values, run time
};

const std::vector<ScenarioExpectation>& shippedScenarioExpectations();

/// GoogleTest prints a parameter by its name.
void PrintTo(const ScenarioExpectation& e, std::ostream* os);

}  // namespace sonoservo::testing
