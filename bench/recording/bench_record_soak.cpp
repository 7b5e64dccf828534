// Soak benchmark of `sonoservo record` (issue #14): for --seconds (600 on record), this process
// publishes what the servo graph publishes at its rates, on both vendors, and a `sonoservo record
// --all` process records it. At the end the recording is read back and every stream's recorded
// count is compared with its published count: "nothing lost" is a measured statement.
//   bench_record_soak --seconds 600 --json bench/results/bench_record_soak.json [--sonoservo PATH]
// Streams (rate, vendor of the writer): probe/image 640x480 mono8 speckle (25 Hz, Fast), the
// segmentation/contour of 400 points, estimation/normals, servo/features (25 Hz, Fast),
// robot/cmd_twist (500 Hz, Cyclone), robot/state and robot/probe_pose (500 Hz, Fast).
#include <sonoservo/mcap/reader.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/qos.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <CLI/CLI.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <thread>

namespace {

using namespace sonoservo;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;
namespace gm = geometry_msgs::msg::dds_;
namespace sm = sonoservo_msgs::msg::dds_;

struct Stream {
  std::string topic;  // DDS name
  double rateHz;
  std::unique_ptr<runtime::RawWriter> writer;
  std::function<void(std::uint64_t)> fill;  // fills the sample for publication i
  const void* sample = nullptr;
  std::size_t bytes = 0;
  std::uint64_t published = 0;
};

std::string nowUtc() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return text;
}

std::string loadavg() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

runtime::TransportOptions transportOptions(runtime::Vendor vendor, int domain, const std::string& name) {
  runtime::TransportOptions o;
  o.vendor = vendor;
  o.domain = domain;
  o.participantName = name;
  return o;
}

void stampOf(std_msgs::msg::dds_::Header_& h, std::uint64_t i) {
  h.stamp().sec(static_cast<std::int32_t>(i / 1000));
  h.stamp().nanosec(static_cast<std::uint32_t>((i % 1000) * 1'000'000));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Soak benchmark of sonoservo record: published vs recorded counts per stream"};
  double seconds = 600;
  int domain = 140;
  std::string json, sonoservoPath = (fs::path(argv[0]).parent_path() / "sonoservo").string(), output;
  app.add_option("--seconds", seconds, "how long to publish");
  app.add_option("--domain", domain, "DDS domain (loopback)");
  app.add_option("--json", json, "results file");
  app.add_option("--sonoservo", sonoservoPath, "the sonoservo executable");
  app.add_option("--output", output, "recording (default: a temporary file, removed)");
  CLI11_PARSE(app, argc, argv);
  const fs::path file =
      output.empty() ? fs::temp_directory_path() / ("soak_" + std::to_string(getpid()) + ".mcap") : fs::path(output);

  auto fast = runtime::makeTransport(transportOptions(runtime::Vendor::FastDds, domain, "soak_fast"));
  auto cyclone = runtime::makeTransport(transportOptions(runtime::Vendor::CycloneDds, domain, "soak_cyclone"));

  sensor_msgs::msg::dds_::Image_ image;
  image.height(480);
  image.width(640);
  image.step(640);
  image.encoding("mono8");
  std::vector<std::vector<std::uint8_t>> frames(8, std::vector<std::uint8_t>(640 * 480));
  std::mt19937 rng(7);
  for (auto& f : frames)
    for (auto& p : f) p = static_cast<std::uint8_t>(std::min(255.0, std::exponential_distribution<>(1.0 / 60)(rng)));
  sm::Contour_ contour;
  contour.points(std::vector<sm::Point2_>(400));
  sm::NormalField_ normals;
  normals.points(std::vector<sm::Point2_>(400));
  normals.normals(std::vector<gm::Vector3_>(400));
  sm::ServoFeatures_ features;
  features.names({"xg", "yg", "alpha", "sqrt_a", "l1", "phi1"});
  features.s(std::vector<double>(6));
  features.interaction_matrix(std::vector<double>(36));
  gm::TwistStamped_ twist;
  sm::RobotState_ state;
  gm::PoseStamped_ pose;

  std::vector<Stream> streams;
  auto add = [&](runtime::Transport& t, const std::string& topic, const runtime::MessageType& type,
                 const runtime::QosProfile& qos, double rate, const void* sample,
                 std::function<void(std::uint64_t)> fill) {
    Stream s;
    s.topic = topic;
    s.rateHz = rate;
    s.writer = t.createWriter(topic, type, qos);
    s.fill = std::move(fill);
    s.sample = sample;
    streams.push_back(std::move(s));
  };
  add(*fast, "rt/probe/image", runtime::messageType<sensor_msgs::msg::dds_::Image_>(), runtime::qos::image(), 25,
      &image, [&](std::uint64_t i) {
        stampOf(image.header(), i);
        image.data(frames[i % frames.size()]);
      });
  add(*fast, "rt/segmentation/contour", runtime::messageType<sm::Contour_>(), runtime::qos::stream(), 25, &contour,
      [&](std::uint64_t i) { contour.frame_sequence(static_cast<std::uint32_t>(i)); });
  add(*fast, "rt/estimation/normals", runtime::messageType<sm::NormalField_>(), runtime::qos::stream(), 25, &normals,
      [&](std::uint64_t i) { normals.frame_sequence(static_cast<std::uint32_t>(i)); });
  add(*fast, "rt/servo/features", runtime::messageType<sm::ServoFeatures_>(), runtime::qos::stream(), 25, &features,
      [&](std::uint64_t i) { features.frame_sequence(static_cast<std::uint32_t>(i)); });
  add(*cyclone, "rt/robot/cmd_twist", runtime::messageType<gm::TwistStamped_>(), runtime::qos::command(500), 500,
      &twist, [&](std::uint64_t i) { stampOf(twist.header(), i); });
  add(*fast, "rt/robot/state", runtime::messageType<sm::RobotState_>(), runtime::qos::robotState(), 500, &state,
      [&](std::uint64_t i) { stampOf(state.header(), i); });
  add(*fast, "rt/robot/probe_pose", runtime::messageType<gm::PoseStamped_>(), runtime::qos::robotState(), 500, &pose,
      [&](std::uint64_t i) { stampOf(pose.header(), i); });

  const pid_t recorder = fork();
  if (recorder == 0) {
    const std::string duration = std::to_string(seconds + 30);  // ended by SIGINT after the drain
    execl(sonoservoPath.c_str(), sonoservoPath.c_str(), "record", "--all", "--domain", std::to_string(domain).c_str(),
          "--duration", duration.c_str(), "-o", file.c_str(), "--quiet", nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::seconds(4));  // discovery and subscription

  // One 500 Hz clock: the 25 Hz streams publish every 20th tick.
  const auto start = Clock::now();
  const auto period = std::chrono::microseconds(2000);
  const std::uint64_t ticks = static_cast<std::uint64_t>(seconds * 500);
  for (std::uint64_t k = 0; k < ticks; ++k) {
    std::this_thread::sleep_until(start + k * period);
    for (auto& s : streams) {
      const auto every = static_cast<std::uint64_t>(500 / s.rateHz);
      if (k % every != 0) continue;
      s.fill(s.published);
      s.writer->write(s.sample);
      ++s.published;
    }
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the last samples reach the recorder
  kill(recorder, SIGINT);
  int status = 0;
  waitpid(recorder, &status, 0);

  std::map<std::string, std::uint64_t> recorded;
  mcap::ReadHandler h;
  h.onMessage = [&](const mcap::MessageView&, const mcap::Channel& c) {
    ++recorded["rt" + c.topic];
    return true;
  };
  const auto report = mcap::readMcap(file.string(), h);
  const double fileMb = static_cast<double>(fs::file_size(file)) / 1e6;
  if (output.empty()) fs::remove(file);

  std::ostringstream out;
  out << "{\n  \"benchmark\": \"bench_record_soak\",\n  \"date\": \"" << nowUtc() << "\",\n  \"loadavg_at_end\": \""
      << loadavg() << "\",\n  \"seconds\": " << seconds
      << ",\n  \"recorder_exit\": " << (WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status))
      << ",\n  \"file_complete\": " << (report.complete ? "true" : "false") << ",\n  \"file_mb\": " << fileMb
      << ",\n  \"streams\": [\n";
  std::uint64_t missing = 0;
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const auto& s = streams[i];
    const std::uint64_t got = recorded[s.topic];
    missing += s.published > got ? s.published - got : 0;
    out << "    {\"topic\": \"" << s.topic.substr(2) << "\", \"rate_hz\": " << s.rateHz
        << ", \"published\": " << s.published << ", \"recorded\": " << got << "}" << (i + 1 < streams.size() ? "," : "")
        << "\n";
    std::cout << s.topic << ": published " << s.published << ", recorded " << got << "\n";
  }
  out << "  ],\n  \"missing\": " << missing << "\n}\n";
  if (!json.empty()) std::ofstream(json) << out.str();
  std::cout << "missing " << missing << ", file " << fileMb << " MB, " << (report.complete ? "complete" : "INCOMPLETE")
            << "\n";
  return missing == 0 && report.complete ? 0 : 1;
}
