// sonoservo sim: runs a scenario in the DDS-free simulated loop and writes its results and plots.
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "run_report.hpp"
#include "sonoservo/results/plots.hpp"
#include "sonoservo/results/result_files.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::cli {
namespace {

// One picture per observed frame, numbered by frame (an image sensor is needed: exact contours
// form no image).
void addFrameWriter(const config::Scenario& scenario, sim::Perception& perception, const std::filesystem::path& dir) {
  if (scenario.world.imaging == config::ImagingMode::Contour)
    throw config::ConfigError("--frames: this scenario forms no images (imaging: contour); use bmode or binary");
  std::filesystem::create_directories(dir);
  sim::SectionSensor* sensor = perception.sensor.get();
  // Numbered by observation (one per trace row that saw an image), not by time step: a target's last
  // frame and the next phase's first are taken at the same time step.
  auto count = std::make_shared<long>(0);
  perception.on_frame = [sensor, dir, count](long /*time step*/, const Pose& pose, const std::vector<Contour>& current,
                                             const std::vector<Contour>& desired) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05ld.png", (*count)++);
    (void)sensor->writeSnapshot(pose, current, desired, (dir / name).string());
  };
}

}  // namespace

void addSimCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("sim",
                                 "Run a scenario in the simulated servo loop (no DDS). Writes DIR/summary.json,\n"
                                 "DIR/trace.csv and PNG plots (feature_errors, velocities, trajectory, contours,\n"
                                 "and normal_errors for model-free runs; with imaging: bmode also the images\n"
                                 "initial.png, target_<k>.png, reached_<k>.png with the current contour in\n"
                                 "green and the desired one in red). Exit status 0 when every target is\n"
                                 "reached, 1 when not, 2 for a bad scenario.");
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("sim_out");
  auto no_plots = std::make_shared<bool>(false);
  cmd->add_option("--scenario", *scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "output directory (created)");
  cmd->add_flag("--no-plots", *no_plots, "skip the PNG plots");
  auto frames = std::make_shared<std::string>();
  cmd->add_option("--frames", *frames,
                  "imaging runs: also write every frame's image as DIR/frame_<n>.png (current contour green,\n"
                  "desired red), for an animation (created)");
  cmd->callback([=] {
    const config::Scenario s = config::loadScenarioFile(*scenario);
    sim::Perception perception = sim::makeDefaultPerception(s);
    if (!frames->empty()) addFrameWriter(s, perception, *frames);
    const results::RunResult r = sim::runScenario(s, perception);
    std::filesystem::create_directories(*out);
    results::writeSummary(r, std::filesystem::path(*out) / "summary.json");
    results::writeTrace(r, std::filesystem::path(*out) / "trace.csv");
    if (!*no_plots) {
      const auto files = results::writePlots(r, *out);
      std::cout << "plots:";
      for (const auto& f : files) std::cout << " " << f.string();
      for (const auto& f : sim::writeSnapshots(s, r, *perception.sensor, *out)) std::cout << " " << f;
      std::cout << "\n";
    }
    printRunReport(r, *out, "sonoservo sim");
    if (!r.ok) throw CLI::RuntimeError(1);
  });
}

}  // namespace sonoservo::cli
