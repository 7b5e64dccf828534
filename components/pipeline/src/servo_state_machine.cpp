#include "sonoservo/pipeline/servo_state_machine.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace sonoservo::pipeline {

std::string_view toString(ServoState state) {
  switch (state) {
    case ServoState::Idle: return "idle";
    case ServoState::Servoing: return "servoing";
    case ServoState::Converged: return "converged";
    case ServoState::Holding: return "holding";
    case ServoState::Fault: return "fault";
    case ServoState::Finished: return "finished";
  }
  return "unknown";
}

std::string_view toString(ServoPhase phase) {
  switch (phase) {
    case ServoPhase::None: return "none";
    case ServoPhase::Excitation: return "excitation";
    case ServoPhase::Servo: return "servo";
    case ServoPhase::Hold: return "hold";
    case ServoPhase::Approach: return "approach";
  }
  return "none";
}

ServoStateMachine::ServoStateMachine(ServoSettings settings)
    : settings_(std::move(settings)),
      law_(settings_.law),
      feedforward_(settings_.compensation, settings_.features.rows(), settings_.period, settings_.law.gain),
      excitation_left_(settings_.excitation_frames),
      extra_excitation_left_(settings_.max_extra_excitation_frames) {
  if (settings_.tolerance <= 0 || !std::isfinite(settings_.tolerance))
    throw std::invalid_argument("servo: tolerance must be a finite number > 0");
  if (settings_.max_iterations < 1) throw std::invalid_argument("servo: max_iterations must be >= 1");
  if (settings_.target_count < 1) throw std::invalid_argument("servo: target_count must be >= 1");
  if (settings_.excitation_frames < 0 || settings_.max_extra_excitation_frames < 0)
    throw std::invalid_argument("servo: excitation frames must be >= 0");
  if (settings_.max_consecutive_faults < 1) throw std::invalid_argument("servo: max_consecutive_faults must be >= 1");
  if (settings_.stall_frames < 0 || !(settings_.stall_ratio > 0.0 && settings_.stall_ratio < 1.0))
    throw std::invalid_argument("servo: stall_frames must be >= 0 and stall_ratio in (0, 1)");
  if (!settings_.excitation_velocity.allFinite())
    throw std::invalid_argument("servo: excitation velocity is not finite");
}

void ServoStateMachine::setTarget(const ServoTargetSpec& target) {
  if (target.s_star.size() != settings_.features.rows())
    throw std::invalid_argument("servo target " + std::to_string(target.id) + ": s* has " +
                                std::to_string(target.s_star.size()) + " values, the feature set has " +
                                std::to_string(settings_.features.rows()));
  if (!target.s_star.allFinite())
    throw std::invalid_argument("servo target " + std::to_string(target.id) + ": s* is not finite");
  if (target.tolerance && !(*target.tolerance > 0 && std::isfinite(*target.tolerance)))
    throw std::invalid_argument("servo target " + std::to_string(target.id) + ": tolerance must be > 0");
  if (target.id < 0) throw std::invalid_argument("servo target id must be >= 0");
  if (settings_.interaction != InteractionChoice::Current) {
    try {
      interaction_star_ = interactionOf(target.desired_sections);
    } catch (const std::exception& e) {
      throw std::invalid_argument("servo target " + std::to_string(target.id) + ": control.interaction " +
                                  std::string(toString(settings_.interaction)) +
                                  " needs L at the target, from its sections with normals: " + e.what());
    }
  }
  target_ = target;
  feedforward_.interrupt();  // s* changes: e jumps
  state_ = ServoState::Servoing;
  reason_.clear();
  iteration_ = 0;
  hold_left_ = 0;
  faults_ = 0;
  within_ = false;
  first_within_ = -1;
  progress_mark_ = std::numeric_limits<double>::infinity();
  since_progress_ = 0;
}

double ServoStateMachine::tolerance() const {
  return target_ && target_->tolerance ? *target_->tolerance : settings_.tolerance;
}

ServoStep ServoStateMachine::base() const {
  ServoStep step;
  step.state = state_;
  step.target_id = target_ ? target_->id : -1;
  step.iteration = iteration_;
  step.reason = state_ == ServoState::Fault ? reason_ : std::string();
  return step;
}

namespace {

std::vector<SectionFeatures> sectionFeatures(const FeatureSet& set, const std::vector<Contour>& sections) {
  if (static_cast<int>(sections.size()) < set.sections())
    throw std::runtime_error("only " + std::to_string(sections.size()) + " section(s) visible, " +
                             std::to_string(set.sections()) + " needed");
  std::vector<SectionFeatures> features;
  for (int k = 0; k < set.sections(); ++k) {
    const Contour& c = sections[k];
    if (!c.hasNormals()) throw std::runtime_error("section " + std::to_string(k) + " has no normals");
    features.push_back(computeSectionFeatures(c));  // validates: empty, NaN, self-intersecting
  }
  return features;
}

}  // namespace

ServoStateMachine::Measurement ServoStateMachine::measure(const ServoFrame& frame) const {
  const FeatureSet& set = settings_.features;
  const std::vector<SectionFeatures> features = sectionFeatures(set, frame.sections);
  Measurement m;
  m.s = set.value(features);
  m.L = set.interaction(features);
  if (target_) m.error = set.error(m.s, target_->s_star);
  return m;
}

Eigen::MatrixXd ServoStateMachine::interactionOf(const std::vector<Contour>& sections) const {
  return settings_.features.interaction(sectionFeatures(settings_.features, sections));
}

// METHOD 6: the matrix the law inverts; the measured L(s) stays in the trace and the status.
Eigen::MatrixXd ServoStateMachine::lawInteraction(const Eigen::MatrixXd& current) const {
  switch (settings_.interaction) {
    case InteractionChoice::Current: return current;
    case InteractionChoice::Desired: return interaction_star_;
    case InteractionChoice::Mean: return 0.5 * (current + interaction_star_);
  }
  return current;
}

// A frame's s, s*, e and L into the step (trace, status, features message).
void ServoStateMachine::report(const Measurement& m, ServoStep& step) const {
  step.has_features = true;
  step.s = m.s;
  step.s_star = target_->s_star;
  step.error = m.error;
  step.interaction = m.L;
  step.error_norm = m.error.norm();
}

ServoStep ServoStateMachine::onFrame(const ServoFrame& frame) {
  if (!target_) {
    ServoStep step = base();
    try {
      const Measurement m = measure(frame);
      step.has_features = true;
      step.s = m.s;
      step.interaction = m.L;
    } catch (const std::exception&) {
      // No target: nothing to servo, a bad frame is not a fault yet.
    }
    return step;
  }
  if (inExcitation(frame.normals_warming_up)) return excitationStep(frame);
  switch (state_) {
    case ServoState::Servoing: return servoStep(frame);
    case ServoState::Fault: return reason_.starts_with(kAbandonedPrefix) ? base() : servoStep(frame);
    case ServoState::Holding: return holdStep(frame);
    default: {
      ServoStep step = base();  // Converged / Finished: the probe stays still
      reportFeatures(frame, step);
      return step;
    }
  }
}

ServoStep ServoStateMachine::onBadFrame(const std::string& reason) {
  feedforward_.interrupt();
  ServoStep step = base();
  if (!target_) return step;
  if (inExcitation(last_warming_up_)) {  // a bad frame stops the open loop for this frame
    step.phase = ServoPhase::Excitation;
    return step;
  }
  if (state_ == ServoState::Holding) {
    step.phase = ServoPhase::Hold;
    if (--hold_left_ <= 0) finishTarget(step);
    return step;
  }
  if (state_ == ServoState::Servoing || (state_ == ServoState::Fault && !reason_.starts_with(kAbandonedPrefix))) {
    step.phase = ServoPhase::Servo;
    return faultStep(step, reason);
  }
  return step;
}

bool ServoStateMachine::targetInProgress() const {
  if (!target_) return false;
  if (state_ == ServoState::Fault) return !reason_.starts_with(kAbandonedPrefix);
  return state_ == ServoState::Servoing || state_ == ServoState::Holding;
}

ServoStep ServoStateMachine::onSilence(double silent, double timeout, double abandon_after) {
  feedforward_.interrupt();
  ServoStep step = base();
  if (!targetInProgress() || !(silent > timeout)) return step;
  // The reason names the limit, not the running duration: the status changes once, not every tick.
  const bool abandon = silent >= abandon_after;
  const std::string what =
      "no frames for " + std::to_string(abandon ? abandon_after : timeout) + " s or more (perception stopped or lost?)";
  step.state = ServoState::Fault;
  step.command = Twist::Zero();
  step.reason = what;
  if (abandon) {
    state_ = ServoState::Fault;
    excitation_left_ = 0;
    excitation_over_ = true;
    reason_ = std::string(kAbandonedPrefix) + what;
    step.reason = reason_;
    step.end = TargetEnd::Abandoned;
  }
  return step;
}

// Whether this frame belongs to the open loop, consuming one of its frames: the configured ones
// first, then extra ones while this frame's or the previous frame's normals are provisional (the
// loop ends after the first trusted frame, so the servo starts on an estimator that has already
// accepted one). Once a frame has been servoed the open loop never returns.
bool ServoStateMachine::inExcitation(bool warming_up) {
  if (excitation_over_) return false;
  if (excitation_left_ > 0) {
    --excitation_left_;
  } else if (extra_excitation_left_ > 0 && (warming_up || last_warming_up_)) {
    --extra_excitation_left_;
  } else {
    excitation_over_ = true;
    return false;
  }
  return true;
}

ServoStep ServoStateMachine::excitationStep(const ServoFrame& frame) {
  feedforward_.interrupt();  // not a servo frame: the next one measures afresh
  ServoStep step = base();
  step.phase = ServoPhase::Excitation;
  last_warming_up_ = frame.normals_warming_up;
  try {
    const Measurement m = measure(frame);
    report(m, step);
    step.command = settings_.excitation_velocity;
  } catch (const std::exception& e) {
    step.reason = e.what();  // the probe stops for this frame; open-loop faults are not counted
  }
  return step;
}

ServoStep ServoStateMachine::servoStep(const ServoFrame& frame) {
  ServoStep step = base();
  step.phase = ServoPhase::Servo;
  Measurement m;
  try {
    m = measure(frame);
  } catch (const std::exception& e) {
    return faultStep(step, e.what());
  }
  report(m, step);
  last_warming_up_ = frame.normals_warming_up;
  const bool within = step.error_norm < tolerance() && !frame.normals_warming_up;
  within_ = within;
  if (within && first_within_ < 0) first_within_ = iteration_;
  if (within && !settings_.run_to_horizon) {
    finishTarget(step);
    return step;
  }
  if (stalled(step.error_norm)) {
    state_ = ServoState::Fault;
    std::ostringstream why;
    why << kAbandonedPrefix << "no progress: |s - s*| stayed above " << settings_.stall_ratio * progress_mark_
        << " for " << since_progress_
        << " servo frames (a fold of the pose-to-features map or a local minimum; more or other features, or a "
           "second section, may remove it)";
    reason_ = why.str();
    return endStep(m, TargetEnd::Abandoned);  // zero command
  }
  const ControlCommand command =
      law_.compute(lawInteraction(m.L), feedforward_.lawError(frame.sequence, m.error, frame.probe_twist));
  step.control_status = command.status;
  if (command.status == ControlStatus::Fault) return faultStep(step, command.reason);
  feedforward_.sent(frame.sequence, m.error, m.L, command.velocity);
  faults_ = 0;
  state_ = ServoState::Servoing;
  reason_.clear();
  step.state = state_;
  step.reason.clear();
  ++iteration_;
  if (iteration_ >= settings_.max_iterations) {
    if (settings_.run_to_horizon && within_) {
      iteration_ = first_within_;
      finishTarget(step);
      return step;
    }
    state_ = ServoState::Fault;
    reason_ = std::string(kAbandonedPrefix) + "not reached within max_iterations (" +
              std::to_string(settings_.max_iterations) + "), |s - s*| = " + std::to_string(step.error_norm);
    ServoStep out = endStep(m, TargetEnd::Unreached);
    out.control_status = command.status;
    return out;  // zero command: the last frame's command is not applied, as in the simulated loop
  }
  step.command = command.velocity;
  step.iteration = iteration_ - 1;  // the frame index this command belongs to
  return step;
}

// While the probe stays still the features are still reported (trace, status), but a frame they
// cannot be computed on is no fault: nothing is commanded from it.
void ServoStateMachine::reportFeatures(const ServoFrame& frame, ServoStep& step) const {
  try {
    const Measurement m = measure(frame);
    report(m, step);
  } catch (const std::exception&) {
  }
}

ServoStep ServoStateMachine::holdStep(const ServoFrame& frame) {
  feedforward_.interrupt();  // not a servo frame: the next one measures afresh
  ServoStep step = base();
  step.phase = ServoPhase::Hold;
  reportFeatures(frame, step);  // holding still anyway; the estimators (upstream) keep receiving frames
  if (--hold_left_ <= 0) finishTarget(step);
  return step;
}

ServoStep ServoStateMachine::faultStep(ServoStep step, const std::string& reason) {
  feedforward_.interrupt();  // not a servo frame: the next one measures afresh
  step.command = Twist::Zero();
  ++faults_;
  state_ = ServoState::Fault;
  reason_ = reason;
  if (faults_ >= settings_.max_consecutive_faults) {
    reason_ = std::string(kAbandonedPrefix) + std::to_string(faults_) + " consecutive bad frames, last: " + reason;
    step.end = TargetEnd::Abandoned;
  }
  step.state = state_;
  step.reason = reason_;
  ++iteration_;  // a held-still frame still counts toward max_iterations
  if (iteration_ >= settings_.max_iterations && !reason_.starts_with(kAbandonedPrefix)) {
    reason_ = std::string(kAbandonedPrefix) + "max_iterations reached with a bad frame: " + reason;
    step.reason = reason_;
    step.end = TargetEnd::Unreached;
  }
  return step;
}

// The servo frame a target ends on without being reached: its features, a zero command.
ServoStep ServoStateMachine::endStep(const Measurement& m, TargetEnd end) const {
  ServoStep out = base();
  out.phase = ServoPhase::Servo;
  out.end = end;
  report(m, out);
  return out;
}

// One servo frame's progress check (ServoSettings::stall_frames).
// Within kStallFloor x the tolerance a loop sits near its floor (a tight tolerance, pixel or
// numerical noise), not on a fold: V1 to 1e-9 spends 250 frames between 3e-9 and 1e-9. (The default
// window, 500 frames, outlasts the two-lobed union's 390 flat frames before it converges.)
bool ServoStateMachine::stalled(double error_norm) {
  constexpr double kStallFloor = 10.0;
  if (settings_.stall_frames <= 0 || settings_.run_to_horizon) return false;
  if (error_norm < kStallFloor * tolerance() || !(error_norm >= settings_.stall_ratio * progress_mark_)) {
    progress_mark_ = error_norm;
    since_progress_ = 0;
    return false;
  }
  return ++since_progress_ >= settings_.stall_frames;
}

// Converged: hold still for the target's hold frames, then report it done (FINISHED after the last).
void ServoStateMachine::finishTarget(ServoStep& step) {
  if (state_ != ServoState::Holding) {
    step.end = TargetEnd::Reached;
    const int id = target_->id;
    hold_left_ = id < static_cast<int>(settings_.hold_frames.size()) ? settings_.hold_frames[id] : 0;
    faults_ = 0;
    reason_.clear();
    if (hold_left_ > 0) {
      state_ = ServoState::Holding;
      step.state = state_;
      step.command = Twist::Zero();
      step.iteration = iteration_;
      step.reason.clear();
      return;
    }
  }
  state_ = lastTarget() ? ServoState::Finished : ServoState::Converged;
  step.state = state_;
  step.command = Twist::Zero();
  step.iteration = iteration_;
  step.reason.clear();
}

}  // namespace sonoservo::pipeline
