#pragma once
// Shared scenes for the snake tests: an ellipsoid imaged by the B-mode simulator, with its truth.
#include "ellipsoid_truth.hpp"
#include "sonoservo/hardware/simulated/bmode_imager.hpp"

namespace sonoservo::imaging::testing {

inline const Ellipsoid& sceneEllipsoid() {
  static const Ellipsoid e{Eigen::Vector3d(0.011, 0.007, 0.009),
                           Pose::fromVector(Vector6d((Vector6d() << 0.001, 0.024, 0.0, 0.2, -0.25, 0.4).finished()))};
  return e;
}

/// Probe pose of frame `i` of a slow motion (0.1 mm, 0.2 mm and 0.003 rad per frame).
inline Pose sceneProbe(int frame) {
  const double s = frame;
  return probeLookingAt(Eigen::Vector3d(0.001 + 1e-4 * s, 0.024, 0.001 + 2e-4 * s), 0.024,
                        Eigen::Vector3d(0.05 + 0.003 * s, -0.1, 0.02));
}

}  // namespace sonoservo::imaging::testing
