#pragma once
// Health of the normal estimation, read by the controller (issue #3 "safety"): it servoes on Ok
// and Degraded, and commands a zero velocity on WarmingUp (open-loop excitation runs instead)
// and on Fault.
#include <string>

namespace sonoservo::estimation {

enum class Health {
  Ok,         ///< normals estimated from well-conditioned data
  WarmingUp,  ///< still inside the SLS start-up (METHOD 9.9): normals not trustworthy yet
  Degraded,   ///< normals usable but weaker (no excitation, guarded points, not star-shaped, ...)
  Fault,      ///< no usable normals this frame (NaN input, lost section, contour jump, ...)
};

std::string healthName(Health health);  ///< "ok", "warming_up", "degraded", "fault"

struct EstimationStatus {
  Health health = Health::WarmingUp;
  std::string reason;       ///< why the health is not Ok (empty when Ok)
  long frames_used = 0;     ///< frames that updated the estimators since the last reset
  int guarded_points = 0;   ///< points whose |K| hit the guard of METHOD 12.1 this frame
  int outlier_points = 0;   ///< normals replaced by a side median of their neighbours this frame
  int repaired_points = 0;  ///< points whose update produced non-finite state and was undone

  /// True when the controller may use the normals (Ok or Degraded).
  bool usable() const { return health == Health::Ok || health == Health::Degraded; }

  /// Raises the health to `worse` (never lowers it) and appends the reason.
  void downgrade(Health worse, const std::string& why);
};

}  // namespace sonoservo::estimation
