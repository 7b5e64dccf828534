#pragma once
// The force loop of hybrid force/vision control (METHOD 10.4), run once per robot period (500 Hz
// - 1 kHz): one translation of the probe (`axis`, vy in the thesis's experiments) follows a
// proportional force law, the other five components come from vision, whose law leaves that axis
// out (ControlLawParameters::excluded_axis).
//
// The controlled force f is the force pressing the probe into the body along +axis: f = -F_axis
// for the sensor's reading F (the force the body applies to the probe, probe frame). The law is
//   v_axis = gain (desired - f),  |v_axis| <= max_speed                     (METHOD 10.4)
// METHOD 10.4 writes vy = k_f (f_meas - f_des) with f_meas signed along the reading, -f here.
//
// Phases: Approach (along +axis at approach_speed, vision ignored, until f >= desired), Track
// (the law above), Retract (after f > max or a saturated sensor: along -axis at retract_speed
// until the contact is released), Rest (zero twist for good: after a retraction, a lost contact,
// a non-finite reading, an approach that found nothing, or stop()). Optional priority switching
// (the thesis's future work): while |f - desired| exceeds `priority_above`, vision pauses (its
// five components are zero) until the error falls below `priority_below` (hysteresis).
#include <limits>
#include <string>

#include "sonoservo/core/pose.hpp"

namespace sonoservo {
inline namespace core {

struct ForceLoopParameters {
  int axis = 1;                     ///< 0, 1, 2: vx, vy, vz (the thesis: vy, along the beam)
  double desired = 2.0;             ///< N, pressing force
  double gain = 0.01;               ///< (m/s)/N
  double max = 8.0;                 ///< N, above it the servo stops and the probe retracts
  double max_speed = 0.01;          ///< m/s, bound on |v_axis| while tracking
  double approach_speed = 0.005;    ///< m/s, along +axis at the start
  double approach_distance = 0.05;  ///< m, at most this far before "no contact" (Rest)
  double retract_speed = 0.01;      ///< m/s, along -axis after an overforce
  double contact_lost_below = 0.2;  ///< N, f below it while tracking or retracting: contact lost / released
  double priority_above = std::numeric_limits<double>::infinity();  ///< N, |f - desired| pausing vision
  double priority_below = std::numeric_limits<double>::infinity();  ///< N, |f - desired| resuming it
  /// Throws std::invalid_argument naming the bad parameter (force.<name>).
  void validate() const;
};

enum class ForcePhase { Approach, Track, Retract, Rest };
std::string_view toString(ForcePhase phase);

/// One robot period of the loop.
struct ForceStep {
  Twist twist = Twist::Zero();  ///< probe body-frame twist to send
  double force = 0.0;           ///< N, the pressing force f of the reading
  ForcePhase phase = ForcePhase::Rest;
  bool vision_paused = false;  ///< priority to force this period
};

class ForceLoop {
 public:
  /// Throws std::invalid_argument (parameters.validate()).
  explicit ForceLoop(const ForceLoopParameters& parameters);

  /// `vision`: the vision twist for this period (its axis component is ignored); `reading`: the
  /// sensor's (fx, fy, fz, tx, ty, tz) in the probe frame; `saturated`: the sensor clipped it;
  /// `period`: s since the last step (> 0).
  ForceStep step(const Twist& vision, const Vector6d& reading, bool saturated, double period);
  /// To rest from now on (the servo is over); keeps any fault.
  void stop();
  /// To rest from now on with `reason` as the fault (a check outside the loop failed: a stale
  /// reading); keeps an earlier fault.
  void abort(std::string reason) { fail(ForcePhase::Rest, std::move(reason)); }

  ForcePhase phase() const { return phase_; }
  /// Why the loop left Approach/Track for Retract or Rest (empty while all is well).
  const std::string& fault() const { return fault_; }
  const ForceLoopParameters& parameters() const { return parameters_; }
  /// f of a reading: the force pressing the probe into the body along +axis.
  double pressingForce(const Vector6d& reading) const { return -reading[parameters_.axis]; }

 private:
  ForceStep track(const Twist& vision, double force);
  void fail(ForcePhase next, std::string reason);

  ForceLoopParameters parameters_;
  ForcePhase phase_ = ForcePhase::Approach;
  std::string fault_;
  double approached_ = 0.0;  ///< m travelled in Approach
  bool paused_ = false;
};

}  // namespace core
}  // namespace sonoservo
