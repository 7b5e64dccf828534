#pragma once
// The servo's DDS-free state machine, the one both drivers run (the simulated loop, components/sim,
// and the graph's servo component): one call per frame turns the current sections (with normals)
// into the frame-rate command, following the target sequence with an open-loop excitation before
// the first target (model-free start-up, METHOD 9.9) that lasts while the normal estimators warm up,
// hold periods after each target (9.7) and fault counting: a bad frame holds the probe still;
// 25 consecutive bad frames abandon the target.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/control_law.hpp"
#include "sonoservo/pipeline/motion_feedforward.hpp"
#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::pipeline {

/// The values match sonoservo_msgs ServoStatus_Constants::STATE_*.
enum class ServoState : std::uint8_t { Idle = 0, Servoing = 1, Converged = 2, Holding = 3, Fault = 4, Finished = 5 };
std::string_view toString(ServoState state);

/// What a frame was used for (the `phase` column of trace.csv).
/// Approach: the force loop brings the probe into contact before the first frame (hybrid control).
enum class ServoPhase { None, Excitation, Servo, Hold, Approach };
std::string_view toString(ServoPhase phase);

/// A target the servo gave up: the status reason starts with this (a transient bad frame is a
/// Fault without it, and the servo resumes on the next good frame).
inline constexpr std::string_view kAbandonedPrefix = "abandoned: ";

struct ServoSettings {
  FeatureSet features = FeatureSet::fromNames({"xg", "yg", "alpha"});
  ControlLawParameters law;
  InteractionChoice interaction = InteractionChoice::Current;
  double tolerance = 1e-6;      ///< default |s - s*| threshold (a target may bring its own)
  int max_iterations = 1000;    ///< servo frames per target
  bool run_to_horizon = false;  ///< keep servoing to max_iterations (noise studies)
  int excitation_frames = 0;    ///< open loop before the first target
  /// Open-loop frames allowed beyond excitation_frames while the normals are still provisional
  /// (ServoFrame::normals_warming_up): the servo never starts on a warming estimator's normals.
  int max_extra_excitation_frames = 250;
  Twist excitation_velocity = Twist::Zero();
  std::vector<int> hold_frames;  ///< per target id; missing ids hold 0 frames
  int target_count = 1;          ///< FINISHED after the last one
  int max_consecutive_faults = 25;
  /// s between frames of consecutive sequence numbers (the camera period).
  double period = 0.04;
  /// No progress (a fold of the pose-to-features map, a local minimum: the loop chatters): when
  /// |s - s*| has not dropped below stall_ratio x its last progress mark for stall_frames servo
  /// frames, the target is abandoned with a fault that says so. Not within 10 x the tolerance
  /// (a floor near a tight tolerance is no fold); 0 disables; never with run_to_horizon (those
  /// runs sit on a floor by design).
  int stall_frames = 500;
  double stall_ratio = 0.9;
  /// Feed-forward of the object's motion (moving organs; motion_feedforward.hpp). None by default.
  MotionCompensationParameters compensation;
};

struct ServoTargetSpec {
  int id = 0;
  Eigen::VectorXd s_star;
  std::optional<double> tolerance;
  /// The target's sections with normals: L(s*) for InteractionChoice Desired or Mean (unused,
  /// and may be empty, with Current).
  std::vector<Contour> desired_sections = {};
};

/// One frame's sections, each with one normal per point (probe frame), largest first.
struct ServoFrame {
  std::uint64_t sequence = 0;
  std::vector<Contour> sections;
  /// The normals are provisional: the model-free estimators are still in their start-up (9.9).
  /// The open loop goes on through the first frame that is no longer provisional, and a target is
  /// not reached on a provisional frame.
  bool normals_warming_up = false;
  /// The probe's twist over the period before this frame, from odometry (motion compensation);
  /// unset: the twist last commanded is assumed.
  std::optional<Twist> probe_twist = std::nullopt;
};

/// How a target's servoing ended, on the frame it ended (None on every other frame).
enum class TargetEnd {
  None,
  Reached,    ///< |s - s*| below tolerance (hold frames follow, if any)
  Unreached,  ///< max_iterations frames without reaching it
  Abandoned,  ///< consecutive bad frames, or no frames for abandon_after s
};

struct ServoStep {
  Twist command = Twist::Zero();
  ServoState state = ServoState::Idle;
  ServoPhase phase = ServoPhase::None;
  int target_id = -1;
  int iteration = 0;  ///< servo frames of this target (at convergence while holding)
  double error_norm = std::nan("");
  std::string reason;  ///< fault reason (empty unless state is Fault)
  TargetEnd end = TargetEnd::None;
  ControlStatus control_status = ControlStatus::Fault;  ///< of the law, when it was computed this frame
  bool has_features = false;                            ///< s, s_star, error, interaction valid
  Eigen::VectorXd s, s_star, error;
  Eigen::MatrixXd interaction;
};

class ServoStateMachine {
 public:
  explicit ServoStateMachine(ServoSettings settings);

  /// A new target (also a repeated one): servoing restarts from this frame on. Throws
  /// std::invalid_argument when s* has the wrong size or is not finite.
  void setTarget(const ServoTargetSpec& target);
  /// Never throws: a bad frame gives a zero command and a Fault with the reason.
  ServoStep onFrame(const ServoFrame& frame);
  /// A frame the caller already rejected (stale, malformed): counted like any bad frame.
  ServoStep onBadFrame(const std::string& reason);
  /// No frame at all for `silent` s > `timeout` (perception stalled, lost or restarting): with a target in
  /// progress, a zero command and a Fault saying so. No frame was seen, so the excitation, hold and
  /// bad-frame counters stay as they are and the next good frame resumes; once `silent` reaches
  /// `abandon_after` s the target is abandoned. Without a target in progress: nothing (base step).
  ServoStep onSilence(double silent, double timeout, double abandon_after);
  /// A target is set and neither reached for good nor abandoned.
  bool targetInProgress() const;

  ServoState state() const { return state_; }
  const ServoSettings& settings() const { return settings_; }
  /// |s - s*| below which the current target counts as reached (its own, else the default).
  double tolerance() const;

 private:
  struct Measurement {
    Eigen::VectorXd s, error;
    Eigen::MatrixXd L;
  };
  Measurement measure(const ServoFrame& frame) const;                         // throws on a bad frame
  Eigen::MatrixXd interactionOf(const std::vector<Contour>& sections) const;  // throws on a bad section
  Eigen::MatrixXd lawInteraction(const Eigen::MatrixXd& current) const;
  void report(const Measurement& m, ServoStep& step) const;
  ServoStep base() const;
  bool inExcitation(bool warming_up);
  ServoStep excitationStep(const ServoFrame& frame);
  ServoStep servoStep(const ServoFrame& frame);
  ServoStep holdStep(const ServoFrame& frame);
  void reportFeatures(const ServoFrame& frame, ServoStep& step) const;
  ServoStep faultStep(ServoStep step, const std::string& reason);
  void finishTarget(ServoStep& step);
  bool stalled(double error_norm);
  ServoStep endStep(const Measurement& m, TargetEnd end) const;
  bool lastTarget() const { return target_ && target_->id + 1 >= settings_.target_count; }

  ServoSettings settings_;
  ControlLaw law_;
  Eigen::MatrixXd interaction_star_;  ///< L(s*) of the active target (Desired, Mean)
  MotionFeedforward feedforward_;
  std::optional<ServoTargetSpec> target_;
  ServoState state_ = ServoState::Idle;
  std::string reason_;
  int excitation_left_;
  int extra_excitation_left_;
  bool excitation_over_ = false;  // the first servo frame has been seen: no more open loop
  bool last_warming_up_ = false;  // the previous good frame's normals were provisional
  int iteration_ = 0;             // servo frames on the current target
  int hold_left_ = 0;
  int faults_ = 0;       // consecutive
  bool within_ = false;  // run_to_horizon: below tolerance on the last frame
  int first_within_ = -1;
  double progress_mark_ = std::numeric_limits<double>::infinity();  // |s - s*| at the last progress
  int since_progress_ = 0;                                          // servo frames since then
};

}  // namespace sonoservo::pipeline
