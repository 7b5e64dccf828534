#include "sonoservo/sim/servo_simulation.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "sonoservo/core/pose_observability.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::sim {
namespace {

using NormalFactory = std::function<std::unique_ptr<NormalProvider>(const Scenario&)>;
using ImagingFactory = std::function<std::unique_ptr<SectionSensor>(const Scenario&)>;

std::map<std::string, NormalFactory>& normalFactories() {
  static std::map<std::string, NormalFactory> factories;
  return factories;
}
std::map<std::string, ImagingFactory>& imagingFactories() {
  static std::map<std::string, ImagingFactory> factories;
  return factories;
}

// Frames of consecutive faults after which a target is abandoned (1 s at 25 Hz): the robot holds
// still meanwhile, and a transient fault (one bad frame) does not end the run.
constexpr int kMaxConsecutiveFaults = 25;
constexpr std::string_view kFaultPrefix = "fault: ";  // trace status of a frame that held the probe still
// Open-loop frames allowed beyond the configured excitation while the estimators warm up.
constexpr int kMaxExtraExcitation = 250;

struct Observation {
  std::vector<SectionFeatures> features;
  std::vector<Contour> sections;  ///< with normals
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

class Loop {
 public:
  Loop(const Scenario& scenario, Perception& perception)
      : scenario_(scenario),
        perception_(perception),
        set_(scenario.featureSet()),
        law_(scenario.control.law),
        pose_(scenario.start_pose) {}

  SimulationResult run() {
    result_.labels = set_.labels();
    try {
      result_.initial_sections = perception_.sensor->observe(pose_);
    } catch (const SectionLost& e) {
      result_.error = std::string("the start pose sees no section: ") + e.what();
      return result_;
    }
    std::vector<Eigen::VectorXd> desired;
    for (const auto& target : scenario_.targets) {
      try {
        desired.push_back(captureTarget(target));
      } catch (const ConfigError&) {
        throw;  // a bad seed point is the scenario's fault, not the run's
      } catch (const std::exception& e) {
        result_.error = "target " + std::to_string(desired.size()) + " cannot be captured: " + e.what();
        return result_;
      }
    }
    openLoop(Phase::Excitation, 0, desired.front(), scenario_.excitation.iterations, scenario_.excitation.velocity);
    bool all = true;
    for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
      TargetResult r = servoTo(static_cast<int>(i), desired[i]);
      all = all && r.converged;
      const bool failed = !r.fault.empty();
      result_.targets.push_back(std::move(r));
      if (failed) break;  // the probe holds still on a fault: later targets are not attempted
      openLoop(Phase::Hold, static_cast<int>(i), desired[i], scenario_.targets[i].hold_iterations, Twist::Zero());
    }
    result_.ok = all && result_.targets.size() == scenario_.targets.size();
    return result_;
  }

 private:
  // The desired features: by default the noise-free exact section at the target pose; with
  // `capture: image` those segmented from the image acquired there (the thesis's desired image).
  // Both are kept when both exist.
  Eigen::VectorXd captureTarget(const TargetSpec& target) {
    std::vector<Contour> exact;
    if (scenario_.hasPhantom()) {
      phantom::SliceOptions options;
      options.points = scenario_.contour_points;
      try {
        exact = phantom::slice(scenario_.phantom, target.pose, options);
      } catch (const phantom::NoSection&) {
        if (scenario_.capture == "exact") throw;
      }
    }
    const auto featuresOf = [this](std::vector<Contour> sections) {
      if (static_cast<int>(sections.size()) < set_.sections())
        throw SectionLost("the target pose shows " + std::to_string(sections.size()) + " section(s), " +
                          std::to_string(set_.sections()) + " needed");
      sections.resize(set_.sections());
      std::vector<SectionFeatures> features;
      for (const auto& c : sections) features.push_back(computeSectionFeatures(Contour{c.points, {}}));
      return std::make_pair(set_.value(features), sections);
    };
    Eigen::VectorXd exact_value;
    std::vector<Contour> exact_sections;
    if (static_cast<int>(exact.size()) >= set_.sections()) std::tie(exact_value, exact_sections) = featuresOf(exact);
    exact_desired_.push_back(exact_value);
    if (scenario_.capture == "image") {
      auto [value, sections] = featuresOf(perception_.sensor->capture(target.pose, target.seed_point));
      desired_sections_.push_back(sections);
      return value;
    }
    if (exact_value.size() == 0) (void)featuresOf(exact);  // throws: too few sections
    desired_sections_.push_back(exact_sections);
    return exact_value;
  }

  Observation observe() {
    Observation obs;
    auto raw = perception_.sensor->observe(pose_);
    if (static_cast<int>(raw.size()) < set_.sections())
      throw SectionLost("only " + std::to_string(raw.size()) + " section(s) visible, " +
                        std::to_string(set_.sections()) + " needed");
    raw.resize(set_.sections());
    obs.sections = perception_.normals->attach(raw, pose_);
    for (const auto& c : obs.sections) obs.features.push_back(computeSectionFeatures(c));
    if (perception_.truth) measureNormalError(obs, *perception_.truth, pose_);
    return obs;
  }

  TraceRow row(int target, int iteration, Phase phase) const {
    TraceRow r;
    r.time = frame_ * scenario_.control.period;
    r.target = target;
    r.iteration = iteration;
    r.phase = phase;
    r.pose = pose_.toVector();
    return r;
  }

  void move(const Twist& v) {
    pose_ = applyBodyTwist(pose_, v, scenario_.control.period);
    ++frame_;
  }

  // Observes the current frame into a trace row (features, error, normal error); false on a
  // bad frame, whose reason becomes the row's fault status.
  bool observeInto(TraceRow& r, Observation& obs) {
    try {
      obs = observe();
      r.s = set_.value(obs.features);
      r.error = set_.error(r.s, r.s_star);
      r.normal_error_mean_deg = obs.normal_error_mean_deg;
      r.normal_error_max_deg = obs.normal_error_max_deg;
    } catch (const std::exception& e) {
      r.status = std::string(kFaultPrefix) + e.what();
      return false;
    }
    if (perception_.on_frame)
      perception_.on_frame(frame_, pose_, obs.sections, current_desired_);  // outside: not a bad frame
    return true;
  }

  // Frames without servoing: the open loop at constant velocity before servoing, which lasts at
  // least until the normal estimators have finished their start-up (METHOD 9.9), or still frames
  // after a target, during which the estimators keep receiving contours with no excitation (9.7).
  // A bad frame stops the probe in either case.
  void openLoop(Phase phase, int target, const Eigen::VectorXd& s_star, int frames, const Twist& velocity) {
    current_desired_ = desired_sections_[target];
    const int limit = frames + kMaxExtraExcitation;
    for (int k = 0; k < frames || (phase == Phase::Excitation && perception_.normals->warmingUp() && k < limit); ++k) {
      TraceRow r = row(target, k, phase);
      r.s_star = s_star;
      Observation obs;
      if (observeInto(r, obs)) {
        r.status = std::string(toString(phase));
        r.velocity = velocity;
      }
      result_.trace.push_back(r);
      move(r.velocity);
    }
  }

  TargetResult servoTo(int index, const Eigen::VectorXd& s_star) {
    TargetResult out;
    out.target_pose = scenario_.targets[index].pose;
    out.desired_sections = desired_sections_[index];
    out.desired_features = s_star;
    out.exact_desired_features = exact_desired_[index];
    current_desired_ = out.desired_sections;
    int faults = 0;
    int first_within = -1;
    Eigen::MatrixXd last_interaction;  // L of the last servoed frame: its rank is taken once, at the end
    Observation last;
    for (int k = 0;; ++k) {
      TraceRow r = row(index, k, Phase::Servo);
      r.s_star = s_star;
      ControlCommand command = holdStill("");
      if (!observeInto(r, last)) {
        command = holdStill(r.status.substr(kFaultPrefix.size()));  // bad frame: the probe holds still
      } else {
        out.feature_error = r.error;
        out.feature_error_norm = r.error.norm();
        out.final_normal_error_mean_deg = last.normal_error_mean_deg;
        out.final_normal_error_max_deg = last.normal_error_max_deg;
        out.reached_sections = last.sections;
        const bool within = out.feature_error_norm < scenario_.control.tolerance && !perception_.normals->warmingUp();
        if (within && first_within < 0) first_within = k;
        out.converged = within;
        if (within && !scenario_.control.run_to_horizon) {
          out.iterations = k;
          r.status = "converged";
          result_.trace.push_back(r);
          break;
        }
        try {
          last_interaction = set_.interaction(last.features);
          command = law_.compute(last_interaction, r.error);
        } catch (const std::exception& e) {
          command = holdStill(e.what());
        }
      }
      r.velocity = command.velocity;
      r.status = command.status == ControlStatus::Fault ? std::string(kFaultPrefix) + command.reason
                                                        : std::string(toString(command.status));
      result_.trace.push_back(r);
      faults = command.status == ControlStatus::Fault ? faults + 1 : 0;
      if (faults >= kMaxConsecutiveFaults) {
        out.fault = command.reason;
        out.converged = false;
        out.iterations = k + 1;
        break;
      }
      if (k + 1 >= scenario_.control.max_iterations) {
        out.iterations = out.converged && first_within >= 0 ? first_within : k + 1;
        break;
      }
      move(command.velocity);
    }
    out.time = out.iterations * scenario_.control.period;
    out.reached_pose = pose_;
    if (last_interaction.size() > 0) out.constrained_dofs = constrainedDofs(last_interaction);
    out.position_error = positionDistance(pose_, out.target_pose);
    out.rotation_error = rotationDistance(pose_, out.target_pose);
    return out;
  }

  const Scenario& scenario_;
  Perception& perception_;
  FeatureSet set_;
  ControlLaw law_;
  Pose pose_;
  long frame_ = 0;
  std::vector<std::vector<Contour>> desired_sections_;
  std::vector<Eigen::VectorXd> exact_desired_;  ///< per target; empty when there is no exact section
  std::vector<Contour> current_desired_;        ///< the active target's sections (frame pictures)
  SimulationResult result_;
};

}  // namespace

std::string_view toString(Phase phase) {
  switch (phase) {
    case Phase::Excitation: return "excitation";
    case Phase::Servo: return "servo";
    case Phase::Hold: return "hold";
  }
  return "servo";
}

void registerNormalSource(const std::string& name, NormalFactory factory) {
  normalFactories()[name] = std::move(factory);
}
void registerImagingMode(const std::string& name, ImagingFactory factory) {
  imagingFactories()[name] = std::move(factory);
}

Perception makeDefaultPerception(const Scenario& s) {
  Perception p;
  if (s.imaging == "contour") {
    p.sensor = std::make_unique<SlicerSensor>(s.phantom, s.contour_points, s.noise.contour_std, s.noise.seed);
  } else if (auto it = imagingFactories().find(s.imaging); it != imagingFactories().end()) {
    p.sensor = it->second(s);
  } else {
    throw ConfigError("imaging: '" + s.imaging + "' is not available in this build");
  }
  if (s.normals == "model") {
    p.normals = std::make_unique<ModelNormals>(s.phantom);
  } else if (auto it = normalFactories().find(s.normals); it != normalFactories().end()) {
    p.normals = it->second(s);
    p.truth = s.hasPhantom() ? &s.phantom : nullptr;  // a volume alone has no known normals
  } else {
    throw ConfigError("normals: '" + s.normals + "' is not available in this build");
  }
  return p;
}

SimulationResult runScenario(const Scenario& scenario) {
  Perception perception = makeDefaultPerception(scenario);
  return runScenario(scenario, perception);
}

SimulationResult runScenario(const Scenario& scenario, Perception& perception) {
  return Loop(scenario, perception).run();
}

std::vector<std::string> writeSnapshots(const Scenario& scenario, const SimulationResult& result, SectionSensor& sensor,
                                        const std::string& dir) {
  std::vector<std::string> files;
  auto write = [&](const Pose& pose, const std::vector<Contour>& current, const std::vector<Contour>& desired,
                   const std::string& name) {
    const std::string path = dir + "/" + name + ".png";
    if (sensor.writeSnapshot(pose, current, desired, path)) files.push_back(path);
  };
  const std::vector<Contour> none;
  const auto& first_desired = result.targets.empty() ? none : result.targets.front().desired_sections;
  write(scenario.start_pose, result.initial_sections, first_desired, "initial");
  for (std::size_t i = 0; i < result.targets.size(); ++i) {
    const auto& t = result.targets[i];
    write(t.target_pose, t.desired_sections, t.desired_sections, "target_" + std::to_string(i + 1));
    write(t.reached_pose, t.reached_sections, t.desired_sections, "reached_" + std::to_string(i + 1));
  }
  return files;
}

}  // namespace sonoservo::sim
