// sonoservo launch FILE: starts the containers of a launch file (one process each, or all in this
// process with --single-process), runs the scenario's target sequence as the mission, records the
// run and stops cleanly: robot at rest first, then the control, perception and robot containers.
// Writes the same summary.json, trace.csv and plots as `sonoservo sim`.
#include <unistd.h>

#include <sonoservo/runtime/component_registry.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "run_report.hpp"
#include "graph_host.hpp"
#include "sonoservo/launch/child_process.hpp"
#include "sonoservo/launch/mission_component.hpp"
#include "sonoservo/results/plots.hpp"
#include "sonoservo/results/result_files.hpp"

namespace sonoservo::cli {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct LaunchOptions {
  std::string file, scenario, out = "launch_out", interfaceAddress;
  int domain = -1;
  double timeout = 0;
  bool single_process = false, no_plots = false;
  std::vector<std::string> peers;
};

// Stop order: whatever commands the robot first (so it comes to rest), the robot driver last.
int stopRank(const launch::ContainerEntry& c) {
  if (c.has("servo") || c.has("command_streamer")) return 0;
  if (c.has("sim_robot")) return 2;
  return 1;
}

std::string selfExecutable() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find the sonoservo executable: " + error.message());
  return path.string();
}

double defaultTimeout(const config::Scenario& s) {
  double frames = s.servo.excitation.iterations;
  for (const auto& t : s.targets) frames += s.servo.control.max_iterations + t.hold_iterations;
  // Under force control the robot first approaches the body: at most approach_distance at approach_speed.
  const double approach = s.servo.force ? s.servo.force->approach_distance / s.servo.force->approach_speed : 0.0;
  return 20.0 + approach + 1.5 * frames * s.servo.control.period;  // start-up (discovery) + the frame budget
}

/// The running graph: child processes or in-process containers, stopped in a safe order.
class Graph {
 public:
  Graph(const launch::LaunchFile& file, const LaunchOptions& o) : file_(file), options_(o) {}

  void start() {
    NetworkOverride network;
    if (!options_.interfaceAddress.empty()) network.interfaceAddress = options_.interfaceAddress;
    network.peers = options_.peers;
    for (const auto& c : file_.containers) {
      if (options_.single_process) {
        containers_.push_back({&c, startContainer(c, file_.domain, network)});
        continue;
      }
      std::vector<std::string> argv{
          selfExecutable(),        "container", file_.file.string(),         "--name", c.name, "--scenario",
          file_.scenario.string(), "--domain",  std::to_string(file_.domain)};
      if (network.interfaceAddress) argv.insert(argv.end(), {"--interface", *network.interfaceAddress});
      for (const auto& p : network.peers) argv.insert(argv.end(), {"--peer", p});
      children_.push_back({&c, launch::ChildProcess::spawn(argv), argv});
      std::cerr << "sonoservo launch: container '" << c.name << "' (" << c.vendor << ") pid "
                << children_.back().process.pid() << "\n";
    }
  }

  /// A container process that ended by itself (crash, bad parameter, killed) and is not respawned,
  /// or empty. A `respawn: true` container is restarted after its delay, up to respawn_max times.
  std::string deadContainer() {
    for (auto& c : children_) {
      if (c.process.running()) continue;
      const std::string what = "container '" + c.entry->name + "' exited (status " +
                               std::to_string(c.process.exitStatus().value_or(-1)) + ")";
      if (!c.entry->respawn || c.restarts >= c.entry->respawn_max)
        return what + (c.restarts > 0 ? " after " + std::to_string(c.restarts) + " restart(s)" : "");
      if (!c.diedAt) {
        c.diedAt = Clock::now();
        std::cerr << "sonoservo launch: " << what << "; respawning in " << c.entry->respawn_delay << " s\n";
      }
      if (Clock::now() - *c.diedAt < std::chrono::duration<double>(c.entry->respawn_delay)) continue;
      c.process = launch::ChildProcess::spawn(c.argv);
      c.diedAt.reset();
      ++c.restarts;
      std::cerr << "sonoservo launch: container '" << c.entry->name << "' respawned (" << c.restarts << " of "
                << c.entry->respawn_max << "), pid " << c.process.pid() << "\n";
    }
    return "";
  }

  /// A container holding the robot is still up.
  bool robotRunning() {
    for (auto& c : children_)
      if (c.entry->has("sim_robot") && c.process.running()) return true;
    for (auto& c : containers_)
      if (c.container && c.entry->has("sim_robot")) return true;
    return false;
  }

  void stopRank(int rank) {
    for (auto& c : children_)
      if (cli::stopRank(*c.entry) == rank) c.process.signal(SIGINT);
    for (auto& c : children_)
      if (cli::stopRank(*c.entry) == rank) {
        const int status = c.process.stop(5s);
        if (status != 0)
          std::cerr << "sonoservo launch: container '" << c.entry->name << "' ended with status " << status << "\n";
      }
    for (auto& c : containers_)
      if (c.container && cli::stopRank(*c.entry) == rank) {
        c.container->shutdownAll();
        c.container.reset();
      }
  }

 private:
  struct Child {
    const launch::ContainerEntry* entry;
    launch::ChildProcess process;
    std::vector<std::string> argv;
    int restarts = 0;
    std::optional<Clock::time_point> diedAt{};
  };
  struct Local {
    const launch::ContainerEntry* entry;
    std::unique_ptr<runtime::Container> container;
  };
  const launch::LaunchFile& file_;
  const LaunchOptions& options_;
  std::vector<Child> children_;
  std::vector<Local> containers_;
};

int runLaunch(const LaunchOptions& o) {
  installStopSignals();
  launch::LaunchOverrides overrides;
  if (!o.scenario.empty()) overrides.scenario = o.scenario;
  if (o.domain >= 0) overrides.domain = o.domain;
  const auto file = launch::loadLaunchFile(o.file, overrides, knownComponentTypes());

  // The mission: its own participant, in this process, in every mode.
  launch::ContainerEntry missionEntry;
  missionEntry.name = "mission";
  missionEntry.vendor = file.mission.vendor;
  YAML::Node parameters;
  parameters["scenario"] = file.scenario.string();
  parameters["capture"] = file.mission.capture;
  missionEntry.components.push_back({"mission", "mission", parameters, false, YAML::Node()});
  NetworkOverride network;
  if (!o.interfaceAddress.empty()) network.interfaceAddress = o.interfaceAddress;
  network.peers = o.peers;
  auto missionContainer = startContainer(missionEntry, file.domain, network);
  auto& mission = dynamic_cast<launch::MissionComponent&>(missionContainer->component("mission"));
  const config::Scenario scenario = config::loadScenarioFile(file.scenario.string());
  const double timeout = o.timeout > 0 ? o.timeout : file.mission.timeout.value_or(defaultTimeout(scenario));
  // Under force control the robot's force loop holds the contact to the end: never still before
  // the control container stops (then the watchdog brings it to rest).
  const bool pressing = scenario.servo.force.has_value();

  Graph graph(file, o);
  graph.start();
  const auto begin = Clock::now();
  std::string failure;
  while (mission.outcome() == launch::MissionAction::None) {
    if (stopRequested().load())
      failure = "interrupted";
    else if (auto dead = graph.deadContainer(); !dead.empty())
      failure = dead;
    else if (std::chrono::duration<double>(Clock::now() - begin).count() > timeout)
      failure = "timeout after " + std::to_string(timeout) + " s (last servo status: " + mission.lastStatus() + ")";
    if (!failure.empty()) {
      mission.abort(failure);
      break;
    }
    std::this_thread::sleep_for(20ms);
  }
  if (!failure.empty()) std::cerr << "sonoservo launch: stopping: " << failure << "\n";

  // Robot at rest first: on success the servo already commands zero; otherwise stopping the
  // control container stops the commands and the robot's watchdog brings it to rest.
  if (failure.empty() && !pressing) {
    const auto until = Clock::now() + 2s;
    while (!mission.robotAtRest(0.1) && Clock::now() < until) std::this_thread::sleep_for(10ms);
  }
  graph.stopRank(0);
  if (graph.robotRunning()) {  // else it stopped with the control container (one process), at rest
    const auto until = Clock::now() + 2s;
    while (!mission.robotAtRest(0.1) && Clock::now() < until) std::this_thread::sleep_for(10ms);
    if (!mission.robotAtRest(0.1)) std::cerr << "sonoservo launch: warning: the robot's pose did not settle\n";
  }
  graph.stopRank(1);
  graph.stopRank(2);
  const results::RunResult result = mission.result();
  missionContainer.reset();

  const std::filesystem::path out(o.out);
  std::filesystem::create_directories(out);
  results::writeSummary(result, out / "summary.json");
  results::writeTrace(result, out / "trace.csv");
  if (!o.no_plots && !result.trace.empty()) {
    std::cout << "plots:";
    for (const auto& f : results::writePlots(result, out)) std::cout << " " << f.string();
    std::cout << "\n";
  }
  printRunReport(result, out, "sonoservo launch");
  return result.ok ? 0 : 1;
}

}  // namespace

void addLaunchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("launch",
                                 "Run a launch file's component graph over DDS (each container a process, or\n"
                                 "all in this one with --single-process), send the scenario's targets in\n"
                                 "sequence, record the run and stop cleanly (robot at rest first). Writes\n"
                                 "DIR/summary.json, DIR/trace.csv and plots like `sonoservo sim`. Exit status 0\n"
                                 "when every target is reached, 1 when not, 2 for a bad launch file.");
  auto o = std::make_shared<LaunchOptions>();
  cmd->add_option("file", o->file, "launch file (*.launch.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--scenario", o->scenario, "replaces the launch file's scenario");
  cmd->add_option("--domain", o->domain, "replaces the launch file's DDS domain (0..232)");
  cmd->add_option("--out", o->out, "output directory (created)");
  cmd->add_option("--timeout", o->timeout, "s; default: mission.timeout or the scenario's frame budget + 20 s");
  cmd->add_flag("--single-process", o->single_process, "run every container in this process");
  cmd->add_flag("--no-plots", o->no_plots, "skip the PNG plots");
  cmd->add_option("--interface", o->interfaceAddress, "IPv4 address of the DDS interface (default 127.0.0.1)");
  cmd->add_option("--peer", o->peers, "IPv4 address of another host of the graph (repeatable)");
  cmd->callback([o] {
    const int status = runLaunch(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace sonoservo::cli
