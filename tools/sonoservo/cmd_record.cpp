// sonoservo record: write the graph's topics into an MCAP file as `ros2 bag record` does
// (components/recording/recorder.hpp). A progress line on stderr; Ctrl-C or --duration ends it.
#include <sonoservo/recording/recorder.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "graph_host.hpp"

namespace sonoservo::cli {
namespace {

struct RecordOptions {
  std::string output = "recording.mcap", vendor = "fastdds", interfaceAddress, compression = "zstd";
  std::vector<std::string> topics, peers;
  bool all = false, quiet = false;
  int domain = 0;
  double duration = 0.0, chunkMiB = 4.0;
};

void progress(const recording::RecorderStats& s, bool final) {
  std::fprintf(stderr, "\rrecording: %zu topics, %llu messages, %.1f MB, %llu dropped, %llu lost%s", s.topics.size(),
               static_cast<unsigned long long>(s.messages), static_cast<double>(s.bytes) / 1e6,
               static_cast<unsigned long long>(s.dropped), static_cast<unsigned long long>(s.lost),
               final ? "\n" : "  ");
}

int record(const RecordOptions& o) {
  installStopSignals();
  recording::RecorderOptions options;
  options.transport =
      transportFor(o.vendor, o.domain, "sonoservo/record",
                   o.interfaceAddress.empty() ? std::nullopt : std::optional(o.interfaceAddress), o.peers);
  options.output = o.output;
  options.topics = o.topics;
  options.all = o.all || o.topics.empty();
  options.writer.compression = mcap::compressionByName(o.compression);
  if (!(o.chunkMiB > 0) || o.chunkMiB > 1024) throw std::invalid_argument("--chunk-size must be in (0, 1024] MiB");
  options.writer.chunkSize = static_cast<std::size_t>(o.chunkMiB * (1 << 20));
  recording::Recorder recorder(options);
  const auto start = std::chrono::steady_clock::now();
  auto lastPrint = start;
  while (!stopRequested().load()) {
    recorder.poll();
    const auto now = std::chrono::steady_clock::now();
    if (o.duration > 0 && now - start >= std::chrono::duration<double>(o.duration)) break;
    if (!recorder.stats().error.empty()) break;
    if (!o.quiet && now - lastPrint > std::chrono::seconds(1)) {
      progress(recorder.stats(), false);
      lastPrint = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  const auto s = recorder.stop();
  if (!o.quiet) progress(s, true);
  for (const auto& skipped : s.skipped) std::cerr << "record: not recorded: " << skipped << "\n";
  for (const auto& t : s.topics) std::cout << t.topic << "  [" << t.type << "]  " << t.messages << " messages\n";
  if (!s.error.empty()) {
    std::cerr << "record: error: " << s.error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void addRecordCommand(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  auto* cmd = app.add_subcommand("record", "Record the graph's topics into an MCAP file (ros2 bag layout).");
  cmd->add_option("-o,--output", o->output, "MCAP file to write (replaced if it exists)");
  cmd->add_option("--topics", o->topics, "topics to record (/probe/image or rt/probe/image)");
  cmd->add_flag("--all", o->all, "record every topic with a writer (the default without --topics)");
  cmd->add_option("--vendor", o->vendor, "fastdds | cyclonedds (either records a mixed graph)");
  cmd->add_option("--domain", o->domain, "DDS domain (0..232)");
  cmd->add_option("--interface", o->interfaceAddress, "IPv4 address of the DDS interface (default 127.0.0.1)");
  cmd->add_option("--peer", o->peers, "IPv4 address of another host (repeatable)");
  cmd->add_option("--duration", o->duration, "stop after S seconds (default: until Ctrl-C)");
  cmd->add_option("--compression", o->compression, "chunk compression: zstd | lz4 | none");
  cmd->add_option("--chunk-size", o->chunkMiB, "MiB of messages per chunk");
  cmd->add_flag("--quiet", o->quiet, "no progress line");
  cmd->callback([o] {
    const int status = record(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace sonoservo::cli
