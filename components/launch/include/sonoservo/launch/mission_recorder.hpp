#pragma once
// The launcher's mission and recorder, DDS-free: computes each target's s* (the same capture as the
// simulated loop), decides when to send the next target (after the servo reports the current one
// converged and held), records what the graph publishes (servo features and status, commands,
// probe poses, force/torque samples) and assembles the same results::RunResult that `sonoservo sim` writes, so both
// runs produce summary.json, trace.csv and plots in one format.
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/pipeline/target_capture.hpp"
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/pipeline/target_capture.hpp"
#include "sonoservo/results/run_result.hpp"

namespace sonoservo::launch {

/// Times are seconds of the message stamps' clock (system clock since the epoch).
struct FeatureSample {
  double stamp = 0;
  int target_id = 0;
  Eigen::VectorXd s, s_star, error;
  Eigen::MatrixXd interaction;  ///< L of the frame (rows x 6); empty when the message's sizes disagree
};
struct StatusSample {
  pipeline::ServoState state = pipeline::ServoState::Idle;
  int target_id = 0;
  int iteration = 0;
  double error_norm = 0;
  std::string reason;
};
struct PoseSample {
  double stamp = 0;
  Pose pose;
};
struct WrenchSample {
  double stamp = 0;
  Vector6d wrench = Vector6d::Zero();  ///< (fx, fy, fz, tx, ty, tz), N and N m, probe frame
};
struct CommandSample {
  double stamp = 0;  ///< the stamp of the frame the command was computed on
  Twist twist = Twist::Zero();
};

enum class MissionAction { None, SendTarget, Done, Failed };

/// The sections (largest first, no normals needed) seen in the image acquired at a target pose:
/// lets the mission capture s* through the graph's own imaging and segmentation.
using SectionCapture =
    std::function<std::vector<Contour>(const config::Scenario& scenario, const Pose& world_T_probe, int target_index)>;

class MissionRecorder {
 public:
  /// Throws std::runtime_error when a target cannot be captured (its pose sees too few sections).
  /// Without `capture`, s* follows the scenario's `capture` rule exactly as `sonoservo sim` does
  /// (pipeline::captureScenarioTarget); with it, s* comes from the sections it returns. Either way
  /// the exact section's s* is kept as exact_desired_features when the phantom shows one.
  explicit MissionRecorder(config::Scenario scenario, SectionCapture capture = {});

  int targetCount() const { return static_cast<int>(targets_.size()); }
  const pipeline::CapturedTarget& target(int index) const { return targets_.at(index); }
  const config::Scenario& scenario() const { return scenario_; }
  /// The target to publish now (0 at the start), or -1 when the mission is over.
  int currentTarget() const { return current_; }
  bool finished() const { return current_ < 0; }

  void onFeatures(const FeatureSample& sample);
  void onCommand(const CommandSample& sample);
  void onPose(const PoseSample& sample);
  /// A force/torque sample (robot/wrench): the trace's fx .. tz and the force figures.
  void onWrench(const WrenchSample& sample);
  /// Under force control: the robot's force loop tracks since `stamp` (its approach is over); the
  /// force figures count from then (a frame acquired before may reach the servo after it).
  void onTracking(double stamp);
  /// SendTarget: currentTarget() moved on; Done: all targets reached; Failed: a target abandoned.
  MissionAction onStatus(const StatusSample& status);
  /// Ends the mission early (timeout, Ctrl-C, a container died): the current target is not reached.
  void abort(const std::string& reason);

  /// The run as `sonoservo sim` reports it (trace velocities and poses matched by stamp).
  results::RunResult result() const;
  std::optional<Pose> latestPose() const;
  /// True when the last poses over `window` (s of stamps) moved less than the given bounds.
  bool atRest(double window, double max_translation, double max_rotation) const;

 private:
  struct Row {
    FeatureSample sample;
    results::Phase phase;
    int iteration;
    std::string status;
  };
  void closeTarget(bool converged, int iterations, const std::string& fault);
  Pose poseAt(double stamp) const;
  void addForceFigures(results::TargetResult& r) const;

  config::Scenario scenario_;
  FeatureSet set_;
  std::vector<pipeline::CapturedTarget> targets_;
  std::vector<Eigen::VectorXd> exact_;  ///< s* of the exact section per target (empty without one)
  int current_ = 0;
  std::vector<Row> rows_;
  std::vector<CommandSample> commands_;
  std::vector<PoseSample> poses_;
  std::vector<WrenchSample> wrenches_;
  double tracking_from_ = std::numeric_limits<double>::infinity();
  std::vector<results::TargetResult> results_;
  std::optional<StatusSample> status_;
  std::vector<int> rows_per_target_;
  int phase_iteration_ = 0;
  results::Phase last_phase_ = results::Phase::Excitation;
  std::optional<std::size_t> last_servo_row_;
  std::string error_;
};

}  // namespace sonoservo::launch
