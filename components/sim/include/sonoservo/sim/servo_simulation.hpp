#pragma once
// The DDS-free simulated servo loop (METHOD 6, 1.4): a driver of the servo pipeline
// (components/pipeline) on a virtual clock. Observe the section, attach normals, run the graph's
// own state machine (features, L, control law, phases), move the virtual probe by the command.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/control_law.hpp"
#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/sim/perception.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::sim {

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
};

struct TargetResult {
  bool converged = false;
  int iterations = 0;  ///< servo commands sent before |s - s*| < tolerance
  double time = 0;     ///< s, iterations * period
  Eigen::VectorXd feature_error;
  double feature_error_norm = 0;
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
};

struct SimulationResult {
  bool ok = false;
  std::vector<std::string> labels;  ///< feature row labels
  std::vector<TargetResult> targets;
  std::vector<TraceRow> trace;
  std::vector<Contour> initial_sections;
  std::string error;  ///< set when the run could not start (start pose sees nothing, ...)
};

/// Builds the perception stages a scenario asks for (imaging mode, normal source).
struct Perception {
  std::unique_ptr<SectionSensor> sensor;
  std::unique_ptr<NormalProvider> normals;
  /// Truth for judging estimated normals (nullptr when normals come from the model itself).
  const phantom::Phantom* truth = nullptr;
  /// Called after each observed frame (frame index, probe pose, current sections, desired ones),
  /// e.g. to write an animation frame; unset by default.
  std::function<void(long, const Pose&, const std::vector<Contour>&, const std::vector<Contour>&)> on_frame;
};
using PerceptionFactory = std::function<Perception(const Scenario&)>;
/// The factory for the modes built into this library (imaging: contour, normals: model). Other
/// modes are added by registerPerception (the estimation and imaging libraries do).
Perception makeDefaultPerception(const Scenario& scenario);
void registerNormalSource(const std::string& name,
                          std::function<std::unique_ptr<NormalProvider>(const Scenario&)> factory);
void registerImagingMode(const std::string& name,
                         std::function<std::unique_ptr<SectionSensor>(const Scenario&)> factory);

SimulationResult runScenario(const Scenario& scenario);
/// Runs with a perception the caller builds and keeps (e.g. to write image snapshots afterwards).
SimulationResult runScenario(const Scenario& scenario, Perception& perception);

/// For imaging sensors: initial.png, target_<k>.png and reached_<k>.png in `dir` (the images at the
/// start, capture and reached poses with current contours green, desired red). Returns the files.
std::vector<std::string> writeSnapshots(const Scenario& scenario, const SimulationResult& result, SectionSensor& sensor,
                                        const std::string& dir);

}  // namespace sonoservo::sim
