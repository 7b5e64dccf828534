#include "sonoservo/launch/mission_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sonoservo/core/pose_observability.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/hardware/simulated/world_imager.hpp"
#include "sonoservo/pipeline/scenario_target.hpp"
#include "sonoservo/results/force_stats.hpp"

namespace sonoservo::launch {
namespace {

using pipeline::ServoState;

std::string statusText(const StatusSample& s) {
  if (s.state == ServoState::Fault) return "fault: " + s.reason;
  return std::string(pipeline::toString(s.state));
}

std::vector<Contour> exactSections(const config::Scenario& scenario, const Pose& pose) {
  if (!scenario.world.hasPhantom()) return {};
  try {
    phantom::SliceOptions options;
    options.points = scenario.servo.contour_points;
    return phantom::slice(scenario.world.phantom, pose, options);
  } catch (const std::exception&) {
    return {};
  }
}

// s* of the exact section at a pose, or empty when the phantom shows none usable there.
Eigen::VectorXd exactFeatures(const config::Scenario& scenario, const FeatureSet& set, const Pose& pose) {
  try {
    return pipeline::captureTarget(scenario.world.phantom, pose, set, scenario.servo.contour_points).s_star;
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace

MissionRecorder::MissionRecorder(config::Scenario scenario, SectionCapture capture)
    : scenario_(std::move(scenario)), set_(scenario_.servo.featureSet()) {
  if (scenario_.targets.empty()) throw std::runtime_error("the scenario has no targets");
  // The scenario's rule, as `sonoservo sim` captures it: the simulated probe's desired image.
  std::unique_ptr<hardware::simulated::Imager> imager;
  if (!capture && scenario_.servo.capture == config::Capture::Image)
    imager = hardware::simulated::makeWorldImager(scenario_.world);
  std::uint64_t captures = 0;
  const pipeline::DesiredSections desired = [&](const Pose& pose, const std::optional<Eigen::Vector2d>& seed) {
    const std::uint64_t frame = hardware::simulated::captureFrameIndex(captures++);
    return pipeline::segmentDesiredImage(scenario_, imager->image(pose, frame), imager->geometry(), pose, seed);
  };
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const Pose& pose = scenario_.targets[i].pose;
    pipeline::ScenarioTarget target;
    try {
      if (capture) {
        target.desired =
            pipeline::targetFromSections(capture(scenario_, pose, static_cast<int>(i)), set_, "the target image");
        if (scenario_.world.hasPhantom()) target.exact_s_star = exactFeatures(scenario_, set_, pose);
      } else {
        target = pipeline::captureScenarioTarget(scenario_, static_cast<int>(i), imager ? desired : nullptr);
      }
    } catch (const std::exception& e) {
      throw std::runtime_error("target " + std::to_string(i) + " cannot be captured: " + e.what());
    }
    targets_.push_back(std::move(target.desired));
    exact_.push_back(std::move(target.exact_s_star));
  }
  rows_per_target_.assign(targets_.size(), 0);
}

void MissionRecorder::onFeatures(const FeatureSample& sample) {
  if (sample.target_id < 0 || sample.target_id >= targetCount()) return;
  const bool holding = status_ && status_->target_id == sample.target_id &&
                       (status_->state == ServoState::Holding || status_->state == ServoState::Converged ||
                        status_->state == ServoState::Finished);
  const int index = rows_per_target_[sample.target_id]++;
  results::Phase phase = holding ? results::Phase::Hold : results::Phase::Servo;
  if (sample.target_id == 0 && index < scenario_.servo.excitation.iterations) phase = results::Phase::Excitation;
  if (rows_.empty() || phase != last_phase_ || rows_.back().sample.target_id != sample.target_id) phase_iteration_ = 0;
  last_phase_ = phase;
  rows_.push_back(Row{sample, phase, phase_iteration_++, status_ ? statusText(*status_) : "idle"});
  if (phase == results::Phase::Servo && sample.target_id == current_) last_servo_row_ = rows_.size() - 1;
}

void MissionRecorder::onCommand(const CommandSample& sample) { commands_.push_back(sample); }
void MissionRecorder::onPose(const PoseSample& sample) { poses_.push_back(sample); }
void MissionRecorder::onWrench(const WrenchSample& sample) { wrenches_.push_back(sample); }
void MissionRecorder::onTracking(double stamp) { tracking_from_ = std::min(tracking_from_, stamp); }

MissionAction MissionRecorder::onStatus(const StatusSample& status) {
  status_ = status;
  if (finished() || status.target_id != current_) return MissionAction::None;
  switch (status.state) {
    case ServoState::Converged:
    case ServoState::Finished:
      closeTarget(true, status.iteration, "");
      if (current_ + 1 < targetCount()) {
        ++current_;
        last_servo_row_.reset();
        return MissionAction::SendTarget;
      }
      current_ = -1;
      return MissionAction::Done;
    case ServoState::Fault:
      if (!status.reason.starts_with(pipeline::kAbandonedPrefix)) return MissionAction::None;
      closeTarget(false, status.iteration, status.reason.substr(pipeline::kAbandonedPrefix.size()));
      current_ = -1;
      return MissionAction::Failed;
    default: return MissionAction::None;
  }
}

// The servo publishes its status only when it changes, so the last status's iteration is that of
// its last change (0 while it servoes); the frames it published features for count as well.
void MissionRecorder::abort(const std::string& reason) {
  if (finished()) return;
  const int reported = status_ && status_->target_id == current_ ? status_->iteration : 0;
  closeTarget(false, std::max(reported, rows_per_target_[current_]), reason);
  current_ = -1;
}

void MissionRecorder::closeTarget(bool converged, int iterations, const std::string& fault) {
  results::TargetResult r;
  r.converged = converged;
  r.iterations = iterations;
  r.time = iterations * scenario_.servo.control.period;
  r.fault = fault;
  r.target_pose = scenario_.targets[current_].pose;
  r.desired_sections = targets_[current_].sections;
  r.desired_features = targets_[current_].s_star;
  r.exact_desired_features = exact_[current_];
  if (last_servo_row_) {
    r.feature_error = rows_[*last_servo_row_].sample.error;
    r.feature_error_norm = r.feature_error.norm();
    const Eigen::MatrixXd& L = rows_[*last_servo_row_].sample.interaction;
    if (L.size() > 0) r.constrained_dofs = constrainedDofs(L);
  } else {
    r.feature_error = Eigen::VectorXd::Constant(set_.rows(), std::nan(""));
    r.feature_error_norm = std::nan("");
  }
  r.reached_pose = latestPose().value_or(scenario_.world.start_pose);
  r.position_error = positionDistance(r.reached_pose, r.target_pose);
  r.rotation_error = rotationDistance(r.reached_pose, r.target_pose);
  r.reached_sections = exactSections(scenario_, r.reached_pose);
  if (static_cast<int>(r.reached_sections.size()) > set_.sections()) r.reached_sections.resize(set_.sections());
  addForceFigures(r);
  results_.push_back(std::move(r));
}

// As `sonoservo sim` counts them: max_force over the target's samples (from its first frame to
// now), force_mean and force_rms_error over its servo phase (the frames of Phase::Servo) once the
// force loop tracks.
void MissionRecorder::addForceFigures(results::TargetResult& r) const {
  if (wrenches_.empty()) return;
  double first = std::numeric_limits<double>::infinity(), servo_first = first, servo_last = -first;
  for (const Row& row : rows_) {
    if (row.sample.target_id != current_) continue;
    first = std::min(first, row.sample.stamp);
    if (row.phase != results::Phase::Servo) continue;
    servo_first = std::min(servo_first, row.sample.stamp);
    servo_last = std::max(servo_last, row.sample.stamp);
  }
  const auto& force = scenario_.servo.force;
  results::ForceStats stats;
  for (const WrenchSample& w : wrenches_) {
    if (w.stamp < first) continue;
    stats.addMagnitude(w.wrench.head<3>().norm());
    if (force && w.stamp >= std::max(servo_first, tracking_from_) && w.stamp <= servo_last)
      stats.addTracking(-w.wrench[force->axis], force->desired);
  }
  r.max_force = stats.max;
  r.force_mean = stats.mean();
  r.force_rms_error = stats.rmsError();
}

std::optional<Pose> MissionRecorder::latestPose() const {
  if (poses_.empty()) return std::nullopt;
  return poses_.back().pose;
}

bool MissionRecorder::atRest(double window, double max_translation, double max_rotation) const {
  if (poses_.size() < 2 || poses_.back().stamp - poses_.front().stamp < window) return false;
  const auto& last = poses_.back();
  for (auto it = poses_.rbegin(); it != poses_.rend() && last.stamp - it->stamp <= window; ++it)
    if (positionDistance(it->pose, last.pose) > max_translation || rotationDistance(it->pose, last.pose) > max_rotation)
      return false;
  return true;
}

Pose MissionRecorder::poseAt(double stamp) const {
  if (poses_.empty()) return scenario_.world.start_pose;
  // Poses arrive in stamp order from one robot; take the last one not after the frame.
  auto it =
      std::upper_bound(poses_.begin(), poses_.end(), stamp, [](double t, const PoseSample& p) { return t < p.stamp; });
  if (it == poses_.begin()) return it->pose;
  return std::prev(it)->pose;
}

results::RunResult MissionRecorder::result() const {
  results::RunResult out;
  out.labels = set_.labels();
  out.targets = results_;
  out.initial_sections = exactSections(scenario_, scenario_.world.start_pose);
  if (static_cast<int>(out.initial_sections.size()) > set_.sections()) out.initial_sections.resize(set_.sections());
  const double t0 = rows_.empty() ? 0.0 : rows_.front().sample.stamp;
  for (const auto& row : rows_) {
    results::TraceRow r;
    r.time = row.sample.stamp - t0;
    r.target = row.sample.target_id;
    r.iteration = row.iteration;
    r.phase = row.phase;
    r.s = row.sample.s;
    r.s_star = row.sample.s_star;
    r.error = row.sample.error;
    r.status = row.status;
    r.pose = poseAt(row.sample.stamp).toVector();
    if (!wrenches_.empty()) {  // the last sample not after the frame
      auto it = std::upper_bound(wrenches_.begin(), wrenches_.end(), row.sample.stamp,
                                 [](double t, const WrenchSample& w) { return t < w.stamp; });
      r.wrench = (it == wrenches_.begin() ? it : std::prev(it))->wrench;
    }
    for (auto it = commands_.rbegin(); it != commands_.rend(); ++it)
      if (std::abs(it->stamp - row.sample.stamp) < 1e-6) {
        r.velocity = it->twist;
        break;
      }
    out.trace.push_back(std::move(r));
  }
  for (const WrenchSample& w : wrenches_) {
    const double magnitude = w.wrench.head<3>().norm();
    out.max_force = std::isnan(out.max_force) ? magnitude : std::max(out.max_force, magnitude);
  }
  if (const auto& force = scenario_.servo.force) out.force = results::ForceReference{force->axis, force->desired};
  out.ok = !results_.empty() && static_cast<int>(results_.size()) == targetCount() &&
           std::all_of(results_.begin(), results_.end(), [](const results::TargetResult& t) { return t.converged; });
  out.error = error_;
  return out;
}

}  // namespace sonoservo::launch
