#pragma once
// The force figures of a target (summary.json's max_force, force_mean, force_rms_error), gathered
// from robot-rate samples the same way by `sonoservo sim` and by the graph's mission.
#include <algorithm>
#include <cmath>

namespace sonoservo::results {

struct ForceStats {
  double max = std::nan("");  ///< N, largest |F| (norm of the sensor's force) read
  double sum = 0.0, sum_squared_error = 0.0;
  long count = 0;  ///< samples of the servo phase (pressing force vs desired)

  /// Any sample of the target: `magnitude` = |F|, N.
  void addMagnitude(double magnitude) { max = std::isnan(max) ? magnitude : std::max(max, magnitude); }
  /// A sample of the servo phase while the force loop tracks: `force` = pressing force f, N.
  void addTracking(double force, double desired) {
    sum += force;
    sum_squared_error += (force - desired) * (force - desired);
    ++count;
  }
  double mean() const { return count > 0 ? sum / count : std::nan(""); }
  double rmsError() const { return count > 0 ? std::sqrt(sum_squared_error / count) : std::nan(""); }
};

}  // namespace sonoservo::results
