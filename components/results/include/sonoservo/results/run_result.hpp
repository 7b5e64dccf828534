#pragma once
// The results of a servo run, whichever driver ran it (`sonoservo sim`'s virtual clock or the
// graph's mission through `sonoservo launch`): one row per frame, one result per target. The
// result files and figures are written from it (result_files.hpp, plots.hpp).
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/pipeline/servo_state_machine.hpp"

namespace sonoservo::results {

/// What a frame was used for (the `phase` column of trace.csv): the state machine's phases.
using Phase = pipeline::ServoPhase;

/// One row of trace.csv: one frame of the loop.
struct TraceRow {
  double time = 0;
  int target = 0;
  int iteration = 0;  ///< frame index within the phase
  Phase phase = Phase::Servo;
  Eigen::VectorXd s, s_star, error;
  Eigen::MatrixXd interaction;  ///< L of the frame (not in trace.csv); empty when not computed
  Twist velocity = Twist::Zero();
  Vector6d pose = Vector6d::Zero();             ///< probe pose [x, y, z, tux, tuy, tuz] when the frame was taken
  std::string status;                           ///< control status, or the fault reason
  double normal_error_mean_deg = std::nan("");  ///< estimated vs true normals (model-free runs)
  double normal_error_max_deg = std::nan("");
  /// (fx, fy, fz, tx, ty, tz), N and N m: the force/torque sensor's sample at the frame (probe
  /// frame, what the body applies to the probe); runs with contact only.
  std::optional<Vector6d> wrench;
  /// The object's displacement d(t) (x, y, z m, tux, tuy, tuz rad; core/object_motion.hpp) at the
  /// frame; runs with `motion:` only.
  std::optional<Vector6d> object;
};

struct TargetResult {
  bool converged = false;
  int iterations = 0;  ///< servo commands sent before |s - s*| < tolerance
  double time = 0;     ///< s, iterations * period
  Eigen::VectorXd feature_error;
  double feature_error_norm = std::numeric_limits<double>::quiet_NaN();  ///< NaN (null): no frame measured
  double position_error = 0;  ///< m, reached pose vs the pose the target was captured at
  double rotation_error = 0;  ///< rad
  /// DOF the feature set fixes at the last servoed frame (rank of L, constrainedDofs); -1 when no
  /// L was computed. Below 6, position_error / rotation_error include motion s does not see.
  int constrained_dofs = -1;
  Pose target_pose, reached_pose;
  std::string fault;  ///< why the target was abandoned, if it was
  std::vector<Contour> desired_sections, reached_sections;
  Eigen::VectorXd desired_features;        ///< s* the loop servoed to (scenario `capture`)
  Eigen::VectorXd exact_desired_features;  ///< s* of the exact section (empty without a phantom)
  double final_normal_error_mean_deg = std::nan("");
  double final_normal_error_max_deg = std::nan("");
  double max_force = std::nan("");  ///< N, largest |f| the force sensor read during the target (contact runs)
  /// Force control: mean pressing force and RMS of (pressing force - desired) over the servo
  /// phase's robot-rate samples (N).
  double force_mean = std::nan("");
  double force_rms_error = std::nan("");
  /// Moving objects (`motion:`), over the tracking window (the servo frames from the first with
  /// |s - s*| < tolerance; the second half of them if none is): RMS of |s - s*|, and of the
  /// probe pose relative to the moving object against the target (m, rad). NaN without motion.
  double tracking_error_rms = std::nan("");
  double tracking_position_error_rms = std::nan("");
  double tracking_rotation_error_rms = std::nan("");
  int tracking_frames = 0;
};

/// The force loop's reference, for runs under hybrid force/vision control.
struct ForceReference {
  int axis = 1;          ///< 0, 1, 2: the probe's x, y, z
  double desired = 0.0;  ///< N, pressing force along +axis (= -F_axis of the sensor's reading)
};

struct RunResult {
  bool ok = false;
  std::vector<std::string> labels;  ///< feature row labels
  std::vector<TargetResult> targets;
  std::vector<TraceRow> trace;
  std::vector<Contour> initial_sections;
  std::string error;                    ///< set when the run could not start (start pose sees nothing, ...)
  double max_force = std::nan("");      ///< N, largest |f| the force sensor read in the whole run
  std::optional<ForceReference> force;  ///< set under force control

  /// True when the frames carry force/torque samples (trace.csv has fx .. tz).
  bool hasWrench() const {
    for (const auto& r : trace)
      if (r.wrench) return true;
    return false;
  }
  /// True when the frames carry the object's displacement (trace.csv has object_x .. object_tuz).
  bool hasObjectMotion() const {
    for (const auto& r : trace)
      if (r.object) return true;
    return false;
  }
};

}  // namespace sonoservo::results
