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
#include "sonoservo/results/run_result.hpp"
#include "sonoservo/sim/perception.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::sim {

/// A run of the simulated loop gives the results every driver of the pipeline reports.
using Phase = results::Phase;
using TraceRow = results::TraceRow;
using TargetResult = results::TargetResult;
using SimulationResult = results::RunResult;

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
using PerceptionFactory = std::function<Perception(const config::Scenario&)>;
/// The factory for the modes built into this library (imaging: contour, normals: model). Other
/// modes are added by registerPerception (the estimation and imaging libraries do).
Perception makeDefaultPerception(const config::Scenario& scenario);
void registerNormalSource(config::NormalSource source,
                          std::function<std::unique_ptr<NormalProvider>(const config::Scenario&)> factory);
void registerImagingMode(config::ImagingMode mode,
                         std::function<std::unique_ptr<SectionSensor>(const config::Scenario&)> factory);

SimulationResult runScenario(const config::Scenario& scenario);
/// Runs with a perception the caller builds and keeps (e.g. to write image snapshots afterwards).
SimulationResult runScenario(const config::Scenario& scenario, Perception& perception);

/// For imaging sensors: initial.png, target_<k>.png and reached_<k>.png in `dir` (the images at the
/// start, capture and reached poses with current contours green, desired red). Returns the files.
std::vector<std::string> writeSnapshots(const config::Scenario& scenario, const SimulationResult& result,
                                        SectionSensor& sensor, const std::string& dir);

}  // namespace sonoservo::sim
