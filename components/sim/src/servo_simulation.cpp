#include "sonoservo/sim/servo_simulation.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "sonoservo/core/pose_observability.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/pipeline/scenario_target.hpp"
#include "sonoservo/pipeline/settings_from_config.hpp"
#include "probe_motion.hpp"

namespace sonoservo::sim {
namespace {

using NormalFactory = std::function<std::unique_ptr<NormalProvider>(const config::Scenario&)>;
using ImagingFactory = std::function<std::unique_ptr<SectionSensor>(const config::Scenario&)>;

std::map<config::NormalSource, NormalFactory>& normalFactories() {
  static std::map<config::NormalSource, NormalFactory> factories;
  return factories;
}
std::map<config::ImagingMode, ImagingFactory>& imagingFactories() {
  static std::map<config::ImagingMode, ImagingFactory> factories;
  return factories;
}

constexpr std::string_view kFaultPrefix = "fault: ";  // trace status of a frame that held the probe still

struct Observation {
  std::vector<Contour> sections;  ///< with normals
  bool warming_up = false;        ///< the normals are provisional (estimator start-up)
  double normal_error_mean_deg = std::nan("");
  double normal_error_max_deg = std::nan("");
};

void measureNormalError(Observation& obs, const phantom::Phantom& truth, const Pose& pose) {
  double sum = 0, worst = 0;
  std::size_t count = 0;
  for (const auto& c : obs.sections) {
    if (c.normals.size() != c.points.size()) continue;
    const auto exact = phantom::normalsAt(truth, pose, c.points);
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      const double cosine = std::abs(exact[k].normalized().dot(c.normals[k].normalized()));  // sign-free (METHOD 9.11)
      const double angle = std::acos(std::min(1.0, cosine)) * 180.0 / std::numbers::pi;
      sum += angle;
      worst = std::max(worst, angle);
      ++count;
    }
  }
  if (count > 0) {
    obs.normal_error_mean_deg = sum / count;
    obs.normal_error_max_deg = worst;
  }
}

bool servoOver(const pipeline::ServoStep& step) {
  return step.end == pipeline::TargetEnd::Unreached || step.end == pipeline::TargetEnd::Abandoned;
}
bool targetDone(const pipeline::ServoStep& step) {
  return step.state == pipeline::ServoState::Converged || step.state == pipeline::ServoState::Finished;
}

// The simulated driver of the servo pipeline on a virtual clock: each frame the sensor images the
// virtual probe, the normal provider attaches normals, the state machine (the graph's, the same
// object) turns them into a command, and the probe moves by that twist for one period.
class Loop {
 public:
  Loop(const config::Scenario& scenario, Perception& perception)
      : scenario_(scenario),
        perception_(perception),
        set_(scenario.servo.featureSet()),
        machine_(pipeline::servoSettings(scenario)),
        motion_(scenario) {}

  SimulationResult run() {
    result_.labels = set_.labels();
    if (const auto& force = scenario_.servo.force) result_.force = results::ForceReference{force->axis, force->desired};
    if (motion_.forceLoop() && !approach()) return result_;
    try {
      perception_.sensor->setWorldTime(now());
      result_.initial_sections = perception_.sensor->observe(motion_.pose());
    } catch (const SectionLost& e) {
      result_.error = std::string("the start pose sees no section: ") + e.what();
      return result_;
    }
    for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
      try {
        targets_.push_back(pipeline::captureScenarioTarget(
            scenario_, static_cast<int>(i), [this](const Pose& pose, const std::optional<Eigen::Vector2d>& seed) {
              return perception_.sensor->capture(pose, seed);
            }));
      } catch (const config::ConfigError&) {
        throw;  // a bad seed point is the scenario's fault, not the run's
      } catch (const std::exception& e) {
        result_.error = "target " + std::to_string(i) + " cannot be captured: " + e.what();
        return result_;
      }
    }
    bool all = true;
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      TargetResult r = runTarget(static_cast<int>(i));
      all = all && r.converged;
      result_.targets.push_back(std::move(r));
      if (!all) break;  // unreached or abandoned: the probe holds still, later targets are not attempted
    }
    result_.ok = all && result_.targets.size() == scenario_.targets.size();
    return result_;
  }

 private:
  // Sections with normals at the current pose, or the reason there are none.
  std::optional<Observation> observe(std::string& problem) {
    try {
      Observation obs;
      const Pose& pose = motion_.pose();
      perception_.sensor->setWorldTime(now());
      auto raw = perception_.sensor->observe(pose);  // the image of the true probe
      if (static_cast<int>(raw.size()) < set_.sections())
        throw SectionLost("only " + std::to_string(raw.size()) + " section(s) visible, " +
                          std::to_string(set_.sections()) + " needed");
      raw.resize(set_.sections());
      // The estimators get the controller's odometry; the model's normals are the object's as it is.
      const Pose believed = motion_.believedPose();
      const bool model = scenario_.servo.normals == config::NormalSource::Model;
      obs.sections = perception_.normals->attach(raw, model ? objectView(believed) : believed);
      obs.warming_up = perception_.normals->warmingUp();
      if (perception_.truth) measureNormalError(obs, *perception_.truth, objectView(pose));
      return obs;
    } catch (const std::exception& e) {
      problem = e.what();
      return std::nullopt;
    }
  }

  double now() const { return frame_ * scenario_.servo.control.period; }
  /// The probe pose relative to the object at rest (the pose itself for a static object).
  Pose objectView(const Pose& world_T_probe) const { return scenario_.world.motion.objectView(world_T_probe, now()); }

  // What the world is at this frame: time, probe pose, the force sensor's sample (contact runs),
  // the object's displacement (moving objects).
  void traceWorld(TraceRow& r) const {
    r.time = now();
    r.pose = motion_.pose().toVector();
    r.wrench = motion_.reading(r.time);
    if (scenario_.world.motion.moving()) r.object = scenario_.world.motion.displacementVector(r.time);
  }

  // One frame through the state machine, traced.
  pipeline::ServoStep frame(int target, TraceRow& r, std::optional<Observation>& obs) {
    std::string problem;
    obs = observe(problem);
    const Pose believed = motion_.believedPose();
    std::optional<Twist> probe_twist;  // odometry over the last period (motion compensation)
    if (previous_believed_)
      probe_twist = logSE3(previous_believed_->inverse() * believed) / scenario_.servo.control.period;
    previous_believed_ = believed;
    const pipeline::ServoStep step =
        obs ? machine_.onFrame({static_cast<std::uint64_t>(frame_), obs->sections, obs->warming_up, probe_twist})
            : machine_.onBadFrame(problem);
    r = TraceRow{};
    traceWorld(r);
    r.target = target;
    r.phase = step.phase == Phase::None ? Phase::Servo : step.phase;
    r.iteration = r.phase == phase_ ? ++phase_frame_ : (phase_frame_ = 0);
    phase_ = r.phase;
    r.s_star = targets_[target].desired.s_star;
    if (step.has_features) {
      r.s = step.s;
      r.error = step.error;
      r.interaction = step.interaction;
    }
    if (obs) {
      r.normal_error_mean_deg = obs->normal_error_mean_deg;
      r.normal_error_max_deg = obs->normal_error_max_deg;
    }
    r.velocity = step.command;
    r.status = statusOf(step, obs ? std::string() : problem);
    result_.trace.push_back(r);
    if (obs && perception_.on_frame) perception_.on_frame(frame_, motion_.pose(), obs->sections, current_desired_);
    return step;
  }

  static std::string statusOf(const pipeline::ServoStep& step, const std::string& problem) {
    if (!problem.empty()) return std::string(kFaultPrefix) + problem;
    if (step.phase == Phase::Excitation || step.phase == Phase::Hold)
      return step.reason.empty() ? std::string(toString(step.phase)) : std::string(kFaultPrefix) + step.reason;
    if (step.end == pipeline::TargetEnd::Reached) return "converged";
    // The horizon, on a good frame: its command is not applied; not a fault of the frame.
    if (step.end == pipeline::TargetEnd::Unreached && step.control_status != ControlStatus::Fault) return "unreached";
    if (step.state == pipeline::ServoState::Fault) return std::string(kFaultPrefix) + step.reason;
    return std::string(toString(step.control_status));
  }

  // One period under the vision twist `v`; the frame's row (the last one) gets the twist the
  // robot was sent (under force control, its force axis is the force loop's).
  void move(const Twist& v, bool servo = false) {
    const Twist sent = motion_.advance(v, frame_ * scenario_.servo.control.period, servo);
    if (motion_.forceLoop() && !result_.trace.empty()) result_.trace.back().velocity = sent;
    ++frame_;
  }

  // The force loop left tracking (overforce, lost contact, bad reading): the target is abandoned
  // with its reason, and the probe retracts (traced, one row per frame) until the loop rests.
  bool forceFault(TargetResult& out) {
    ForceLoop* force = motion_.forceLoop();
    if (!force || force->fault().empty()) return false;
    out.converged = false;
    out.fault = force->fault();
    out.reached_pose = motion_.pose();
    reached_time_ = now();
    retract();
    return true;
  }

  void takeForceStats(TargetResult& out) {
    const ForceStats stats = motion_.takeStats();
    out.max_force = stats.max;
    out.force_mean = stats.mean();
    out.force_rms_error = stats.rmsError();
    if (!std::isnan(stats.max))
      result_.max_force = std::isnan(result_.max_force) ? stats.max : std::max(result_.max_force, stats.max);
  }

  // Hybrid control starts in contact: along the force axis at the approach speed until the force
  // reaches the desired value (ForceLoop), one traced row per frame period. False (and the run's
  // error set) when it ends without contact or with a fault.
  bool approach() {
    ForceLoop& force = *motion_.forceLoop();
    const double period = scenario_.servo.control.period;
    const long limit = static_cast<long>(std::ceil(force.parameters().approach_distance /
                                                   force.parameters().approach_speed / period)) +
                       2;
    for (long n = 0; force.phase() == ForcePhase::Approach && n <= limit; ++n) forceRow(Phase::Approach, n, "approach");
    retract();
    const ForceStats stats = motion_.takeStats();
    result_.max_force = stats.max;
    if (force.phase() == ForcePhase::Track) return true;
    result_.error = "approach: " + (force.fault().empty() ? std::string("no contact") : force.fault());
    force.stop();
    forceRow(Phase::Hold, 0, std::string(kFaultPrefix) + result_.error);  // the probe at rest
    return false;
  }

  // A frame period of the force loop alone (no image used), traced.
  void forceRow(Phase phase, long n, const std::string& status) {
    TraceRow r;
    traceWorld(r);
    r.target = static_cast<int>(result_.targets.size());
    r.phase = phase;
    r.iteration = static_cast<int>(n);
    r.status = status;
    result_.trace.push_back(r);
    move(Twist::Zero());
  }

  // After an overforce the force loop retracts until the contact is released (at most 10 s), then
  // rests.
  void retract() {
    ForceLoop& force = *motion_.forceLoop();
    if (force.phase() != ForcePhase::Retract) return;
    const long limit = static_cast<long>(std::ceil(10.0 / scenario_.servo.control.period));
    for (long n = 0; force.phase() == ForcePhase::Retract && n < limit; ++n)
      forceRow(Phase::Hold, n, std::string(kFaultPrefix) + force.fault());
    force.stop();
  }

  // Frames until the target is reached and held, unreached or abandoned: the open loop first
  // (first target only; it lasts at least until the normal estimators have finished their
  // start-up, METHOD 9.9), then servoing, then still frames during which the estimators keep
  // receiving contours with no excitation (9.7). A bad frame holds the probe still.
  TargetResult runTarget(int index) {
    const pipeline::ScenarioTarget& target = targets_[index];
    TargetResult out;
    out.target_pose = scenario_.targets[index].pose;
    out.desired_sections = target.desired.sections;
    out.desired_features = target.desired.s_star;
    out.exact_desired_features = target.exact_s_star;
    current_desired_ = out.desired_sections;
    phase_ = Phase::None;
    machine_.setTarget({index, target.desired.s_star, std::nullopt, target.desired.sections});
    const auto& settings = machine_.settings();
    const long limit = settings.excitation_frames + settings.max_extra_excitation_frames + settings.max_iterations +
                       (index < static_cast<int>(settings.hold_frames.size()) ? settings.hold_frames[index] : 0) + 2;
    int servo_frames = 0;
    Eigen::MatrixXd last_interaction;
    const std::size_t first_row = result_.trace.size();
    for (long n = 0;; ++n) {
      if (n > limit) throw std::logic_error("simulated loop: target " + std::to_string(index) + " never ended");
      TraceRow r;
      std::optional<Observation> obs;
      const pipeline::ServoStep step = frame(index, r, obs);
      if (step.phase == Phase::Servo) {  // the hold after a reached target is Phase::Hold
        ++servo_frames;
        if (step.has_features) {
          out.feature_error = step.error;
          out.feature_error_norm = step.error.norm();
          out.reached_sections = obs ? obs->sections : out.reached_sections;
          out.final_normal_error_mean_deg = r.normal_error_mean_deg;
          out.final_normal_error_max_deg = r.normal_error_max_deg;
          last_interaction = step.interaction;
        }
        if (step.end != pipeline::TargetEnd::None) {
          out.converged = step.end == pipeline::TargetEnd::Reached;
          out.iterations = out.converged ? step.iteration : servo_frames;
          if (step.end == pipeline::TargetEnd::Abandoned)  // as the graph's mission reports it
            out.fault = step.reason.starts_with(pipeline::kAbandonedPrefix)
                            ? step.reason.substr(pipeline::kAbandonedPrefix.size())
                            : step.reason;
          out.reached_pose = motion_.pose();
          reached_time_ = now();
        }
      }
      if (servoOver(step) || targetDone(step)) break;
      move(step.command, step.phase == Phase::Servo);
      if (forceFault(out)) {
        out.iterations = servo_frames;
        break;
      }
    }
    if (!out.converged && motion_.forceLoop()) motion_.forceLoop()->stop();  // the servo is over: at rest
    move(Twist::Zero());  // the frame that ended the target took its period too
    takeForceStats(out);
    out.time = out.iterations * scenario_.servo.control.period;
    if (last_interaction.size() > 0) out.constrained_dofs = constrainedDofs(last_interaction);
    // Against the object as it was when the target ended (the pose itself for a static object).
    const Pose relative = scenario_.world.motion.objectView(out.reached_pose, reached_time_);
    out.position_error = positionDistance(relative, out.target_pose);
    out.rotation_error = rotationDistance(relative, out.target_pose);
    if (scenario_.world.motion.moving()) measureTracking(out, first_row);
    return out;
  }

  // Moving objects: the tracking figures over the target's servo rows (TargetResult).
  void measureTracking(TargetResult& out, std::size_t first_row) const {
    const double tolerance = machine_.tolerance();
    std::vector<const TraceRow*> rows;
    for (std::size_t i = first_row; i < result_.trace.size(); ++i) {
      const TraceRow& r = result_.trace[i];
      if (r.phase == Phase::Servo && r.error.size() > 0) rows.push_back(&r);
    }
    std::size_t from = rows.size() / 2;  // never converged: the second half
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i]->error.norm() < tolerance) {
        from = i;
        break;
      }
    double e2 = 0, p2 = 0, r2 = 0;
    for (std::size_t i = from; i < rows.size(); ++i) {
      const Pose relative = scenario_.world.motion.objectView(Pose::fromVector(rows[i]->pose), rows[i]->time);
      e2 += rows[i]->error.squaredNorm();
      p2 += std::pow(positionDistance(relative, out.target_pose), 2);
      r2 += std::pow(rotationDistance(relative, out.target_pose), 2);
    }
    const std::size_t n = rows.size() - from;
    out.tracking_frames = static_cast<int>(n);
    if (n == 0) return;
    out.tracking_error_rms = std::sqrt(e2 / n);
    out.tracking_position_error_rms = std::sqrt(p2 / n);
    out.tracking_rotation_error_rms = std::sqrt(r2 / n);
  }

  const config::Scenario& scenario_;
  Perception& perception_;
  FeatureSet set_;
  pipeline::ServoStateMachine machine_;
  ProbeMotion motion_;  ///< the virtual probe, its contact and force loop
  long frame_ = 0;
  Phase phase_ = Phase::None;  ///< of the previous frame, for the per-phase frame index
  int phase_frame_ = 0;
  std::vector<pipeline::ScenarioTarget> targets_;
  std::vector<Contour> current_desired_;   ///< the active target's sections (frame pictures)
  double reached_time_ = 0.0;              ///< s, when the active target ended (moving objects)
  std::optional<Pose> previous_believed_;  ///< the odometry at the previous traced frame
  SimulationResult result_;
};

}  // namespace

void registerNormalSource(config::NormalSource source, NormalFactory factory) {
  normalFactories()[source] = std::move(factory);
}
void registerImagingMode(config::ImagingMode mode, ImagingFactory factory) {
  imagingFactories()[mode] = std::move(factory);
}

Perception makeDefaultPerception(const config::Scenario& s) {
  Perception p;
  if (s.world.imaging == config::ImagingMode::Contour) {
    p.sensor = std::make_unique<SlicerSensor>(s.world.phantom, s.world.contour_points, s.world.noise, s.world.contact,
                                              s.world.motion);
  } else if (auto it = imagingFactories().find(s.world.imaging); it != imagingFactories().end()) {
    p.sensor = it->second(s);
  } else {
    throw config::ConfigError("imaging: '" + config::imagingModeName(s.world.imaging) +
                              "' is not available in this build");
  }
  if (s.servo.normals == config::NormalSource::Model) {
    p.normals = std::make_unique<ModelNormals>(s.world.phantom);
  } else if (auto it = normalFactories().find(s.servo.normals); it != normalFactories().end()) {
    p.normals = it->second(s);
    p.truth = s.world.hasPhantom() ? &s.world.phantom : nullptr;  // a volume alone has no known normals
  } else {
    throw config::ConfigError("normals: '" + config::normalSourceName(s.servo.normals) +
                              "' is not available in this build");
  }
  return p;
}

SimulationResult runScenario(const config::Scenario& scenario) {
  Perception perception = makeDefaultPerception(scenario);
  return runScenario(scenario, perception);
}

SimulationResult runScenario(const config::Scenario& scenario, Perception& perception) {
  return Loop(scenario, perception).run();
}

std::vector<std::string> writeSnapshots(const config::Scenario& scenario, const SimulationResult& result,
                                        SectionSensor& sensor, const std::string& dir) {
  std::vector<std::string> files;
  auto write = [&](const Pose& pose, const std::vector<Contour>& current, const std::vector<Contour>& desired,
                   const std::string& name) {
    const std::string path = dir + "/" + name + ".png";
    if (sensor.writeSnapshot(pose, current, desired, path)) files.push_back(path);
  };
  const std::vector<Contour> none;
  const auto& first_desired = result.targets.empty() ? none : result.targets.front().desired_sections;
  write(scenario.world.start_pose, result.initial_sections, first_desired, "initial");
  for (std::size_t i = 0; i < result.targets.size(); ++i) {
    const auto& t = result.targets[i];
    write(t.target_pose, t.desired_sections, t.desired_sections, "target_" + std::to_string(i + 1));
    write(t.reached_pose, t.reached_sections, t.desired_sections, "reached_" + std::to_string(i + 1));
  }
  return files;
}

}  // namespace sonoservo::sim
