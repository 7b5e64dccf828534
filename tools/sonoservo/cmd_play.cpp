// sonoservo play: republish an MCAP recording into the graph with its timing and QoS
// (components/recording/player.hpp).
#include <sonoservo/recording/offline.hpp>
#include <sonoservo/recording/player.hpp>

#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "graph_host.hpp"

namespace sonoservo::cli {
namespace {

struct PlayOptions {
  std::string input, vendor = "fastdds", interfaceAddress, scenario, out;
  std::vector<std::string> topics, peers;
  bool loop = false, quiet = false, offline = false, noPlots = false, restamp = false;
  int domain = 0;
  double rate = 1.0, delay = 1.0;
};

int processOffline(const PlayOptions& o) {
  if (o.scenario.empty() || o.out.empty()) throw std::invalid_argument("play --offline needs --scenario and --out");
  const auto r = recording::processOffline({o.input, o.scenario, o.out, !o.noPlots});
  std::cout << "offline: " << r.images << " images, " << r.segmented << " segmented, " << r.withNormals
            << " with normals, " << r.withTarget << " with s*, " << r.skipped << " messages skipped; time 0 = stamp "
            << r.firstStamp << " ns\n";
  for (const auto& p : r.problems) std::cerr << "offline: " << p << "\n";
  for (const auto& f : r.files) std::cout << "wrote " << f.string() << "\n";
  if (r.error) {
    std::cerr << "play: error: " << *r.error << " (every frame before it was processed)\n";
    return 1;
  }
  return r.segmented > 0 ? 0 : 1;
}

int playFile(const PlayOptions& o) {
  if (o.offline) return processOffline(o);
  installStopSignals();
  recording::PlayerOptions options;
  options.transport =
      transportFor(o.vendor, o.domain, "sonoservo/play",
                   o.interfaceAddress.empty() ? std::nullopt : std::optional(o.interfaceAddress), o.peers);
  options.input = o.input;
  options.rate = o.rate;
  options.loop = o.loop;
  options.topics = o.topics;
  options.delay = o.delay;
  options.restamp = o.restamp;
  std::uint64_t lastShown = 0;
  const auto report = recording::play(options, stopRequested(), [&](const recording::PlayReport& r) {
    if (!o.quiet && r.published >= lastShown + 100) {
      std::fprintf(stderr, "\rplaying: %llu messages", static_cast<unsigned long long>(r.published));
      lastShown = r.published;
    }
  });
  if (!o.quiet) std::fprintf(stderr, "\rplaying: %llu messages\n", static_cast<unsigned long long>(report.published));
  for (const auto& w : report.warnings) std::cerr << "play: warning: " << w << "\n";
  if (report.undecodable > 0)
    std::cerr << "play: " << report.undecodable << " messages did not decode as their type and were not published\n";
  std::cout << "published " << report.published << " messages"
            << (report.loops > 1 ? " in " + std::to_string(report.loops) + " loops" : "") << "\n";
  if (report.error) {
    std::cerr << "play: error: " << *report.error << " (every message before it was played)\n";
    return 1;
  }
  return 0;
}

}  // namespace

void addPlayCommand(CLI::App& app) {
  auto o = std::make_shared<PlayOptions>();
  auto* cmd = app.add_subcommand("play", "Replay an MCAP recording into the graph (recorded timing and QoS).");
  cmd->add_option("file", o->input, "MCAP file (from `sonoservo record`, `ros2 bag record` or any ros2 MCAP writer)")
      ->required();
  cmd->add_option("--rate", o->rate, "playback speed factor (2: twice as fast)");
  cmd->add_flag("--loop", o->loop, "start again at the end, until Ctrl-C");
  cmd->add_option("--topics", o->topics, "only these topics");
  cmd->add_option("--vendor", o->vendor, "fastdds | cyclonedds");
  cmd->add_option("--domain", o->domain, "DDS domain (0..232)");
  cmd->add_option("--interface", o->interfaceAddress, "IPv4 address of the DDS interface (default 127.0.0.1)");
  cmd->add_option("--peer", o->peers, "IPv4 address of another host (repeatable)");
  cmd->add_option("--delay", o->delay, "s to wait for readers to match before the first message");
  cmd->add_flag("--quiet", o->quiet, "no progress line");
  cmd->add_flag("--restamp", o->restamp,
                "shift every header stamp so the first message is stamped now (the servo refuses stale frames)");
  cmd->add_flag("--offline", o->offline,
                "no DDS: segment, compute features and normals frame by frame into --out (trace.csv, figures)");
  cmd->add_option("--scenario", o->scenario, "offline: the scenario whose segmentation, features and estimator to use");
  cmd->add_option("--out", o->out, "offline: the output folder");
  cmd->add_flag("--no-plots", o->noPlots, "offline: trace.csv only");
  cmd->callback([o] {
    const int status = playFile(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace sonoservo::cli
