// sonoservo container FILE --name NAME: runs one container of a launch file until SIGINT/SIGTERM
// (for running parts of a graph on different hosts; `sonoservo launch` starts one per container).
#include <chrono>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "graph_host.hpp"

namespace sonoservo::cli {

void addContainerCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("container",
                                 "Run one container of a launch file (its components on one DDS participant)\n"
                                 "until SIGINT/SIGTERM, then shut it down cleanly.");
  struct Options {
    std::string file, name, scenario, interfaceAddress;
    int domain = -1;
    std::vector<std::string> peers;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("file", o->file, "launch file (*.launch.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--name", o->name, "container to run")->required();
  cmd->add_option("--scenario", o->scenario, "replaces the launch file's scenario");
  cmd->add_option("--domain", o->domain, "replaces the launch file's DDS domain (0..232)");
  cmd->add_option("--interface", o->interfaceAddress, "IPv4 address of the DDS interface (default 127.0.0.1)");
  cmd->add_option("--peer", o->peers, "IPv4 address of another host of the graph (repeatable)");
  cmd->callback([o] {
    installStopSignals();
    launch::LaunchOverrides overrides;
    if (!o->scenario.empty()) overrides.scenario = o->scenario;
    if (o->domain >= 0) overrides.domain = o->domain;
    const auto file = launch::loadLaunchFile(o->file, overrides, knownComponentTypes());
    const auto& entry = file.container(o->name);
    NetworkOverride network;
    if (!o->interfaceAddress.empty()) network.interfaceAddress = o->interfaceAddress;
    network.peers = o->peers;
    auto container = startContainer(entry, file.domain, network);
    std::cerr << "sonoservo container '" << entry.name << "' (" << entry.vendor << ", domain " << file.domain
              << ") running:";
    for (const auto& c : container->componentNames()) std::cerr << " " << c;
    std::cerr << std::endl;
    while (!stopRequested().load()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    container->shutdownAll();
    container.reset();
    std::cerr << "sonoservo container '" << entry.name << "' stopped" << std::endl;
  });
}

}  // namespace sonoservo::cli
