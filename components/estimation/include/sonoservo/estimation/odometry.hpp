#pragma once
// Contour points in the initial probe frame {Ri} from the robot odometry (METHOD 1.1, 9.3).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::estimation {

/// The probe frame {Ri} frozen at the first pose it sees; afterwards it maps probe-frame image
/// points to {Ri}: iP = iRs sP + its (METHOD 9.3).
class InitialFrame {
 public:
  /// Freezes {Ri} := {Rs} at the first call, then returns iTs = (world_T_Ri)^-1 world_T_probe.
  /// Throws std::invalid_argument for a non-finite pose.
  Pose initialTProbe(const Pose& world_T_probe);

  bool frozen() const { return world_T_initial_.has_value(); }
  const Pose& worldTInitial() const;  ///< throws std::logic_error before the first pose
  void reset() { world_T_initial_.reset(); }

 private:
  std::optional<Pose> world_T_initial_;
};

/// Image points (x, y, 0) of {Rs} expressed in {Ri}, as the columns of a 3 x L matrix.
Eigen::Matrix3Xd imagePointsInInitialFrame(const std::vector<Eigen::Vector2d>& image_points,
                                           const Pose& initial_T_probe);

}  // namespace sonoservo::estimation
