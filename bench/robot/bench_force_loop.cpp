// Force-loop period jitter (issue #12, METHOD 10.4): how regularly the robot's force loop runs.
// One `sim_robot` component under force control (the scenario's contact:, force_sensor: and force:)
// in a container with `realtime: true` (SCHED_FIFO when the process may), fed a 500 Hz stream of
// zero twists by a second participant, as the command streamer feeds it in the graph. Once its
// approach is over (robot/force_status in PHASE_TRACK) the bench reads `--seconds` of
// robot/force_status: each sample is stamped in the control period that ran the force loop and
// carries the period's sequence number (frame_id "probe#<n>"), so the periods between consecutive
// sequence numbers are the loop's own (delivery delays do not enter; a lost sample is counted, not
// taken for a late period). Reported per rate: mean period, standard deviation, 99th percentile
// and maximum of |period - 1/rate|, samples lost, and the force error over the window.
//   bench_force_loop [--rates 500,1000] [--seconds 20] [--vendor fastdds|cyclonedds]
//                    [--domain N] [--scenario FILE] [--json FILE]
// The domain defaults to 229 (loopback only, bringup/dds profiles of the runtime).
#include <sonoservo/runtime/container.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "sonoservo/graph/message_conversions.hpp"

namespace {

using namespace sonoservo;
namespace so = sonoservo_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<double> rates{500.0, 1000.0};
  double seconds = 20.0;
  std::string vendor = "fastdds";
  int domain = 229;
  std::string scenario = SONOSERVO_DEFAULT_SCENARIO;
  std::string json;
};

struct Sample {
  std::uint32_t sequence = 0;
  std::int64_t stamp_ns = 0;
  std::uint8_t phase = 0;
  double force = 0, desired = 0;
};

struct Run {
  double rate = 0;
  std::size_t periods = 0, lost = 0;
  double mean_ms = 0, std_ms = 0, p99_dev_ms = 0, max_dev_ms = 0;
  double force_rms_error = 0;
  std::string fault;
};

runtime::Vendor vendorOf(const std::string& name) {
  if (name == "fastdds") return runtime::Vendor::FastDds;
  if (name == "cyclonedds") return runtime::Vendor::CycloneDds;
  throw std::invalid_argument("--vendor: fastdds or cyclonedds, not '" + name + "'");
}

/// The 500 Hz zero-twist stream of the command streamer, from its own participant.
class CommandStream {
 public:
  CommandStream(runtime::Transport& transport)
      : writer_(transport.createWriter("rt/robot/cmd_twist", runtime::messageType<gm::TwistStamped_>(),
                                       runtime::qos::command(500.0))) {
    thread_ = std::thread([this] {
      auto next = Clock::now();
      while (running_) {
        gm::TwistStamped_ c;
        c.header().stamp(graph::nowMsg());
        c.header().frame_id("probe");
        writer_->write(&c);
        next += std::chrono::microseconds(2000);
        std::this_thread::sleep_until(next);
      }
    });
  }
  ~CommandStream() {
    running_ = false;
    thread_.join();
  }

 private:
  std::unique_ptr<runtime::RawWriter> writer_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::ceil(q * v.size()) - 1))];
}

Run measure(const Options& o, double rate) {
  const runtime::Vendor vendor = vendorOf(o.vendor);
  runtime::ContainerOptions container_options;
  container_options.name = "force_bench";
  container_options.transport.vendor = vendor;
  container_options.transport.domain = o.domain;
  container_options.transport.participantName = "force_bench";
  runtime::Container container(container_options);
  std::ostringstream parameters;
  parameters << "{state_rate: " << rate << ", scenario: '" << o.scenario << "'}";
  container.load({"sim_robot", "robot", YAML::Load(parameters.str()), /*realtime=*/true, {}});
  runtime::TransportOptions peer_options = container_options.transport;
  peer_options.participantName = "force_bench_peer";
  auto peer = runtime::makeTransport(peer_options);
  std::mutex mutex;
  std::vector<Sample> samples;
  bool recording = false;
  auto reader = peer->createReader(
      "rt/robot/force_status", runtime::messageType<so::ForceStatus_>(), runtime::qos::robotState(),
      [&](void* data, const runtime::SampleMeta&) {
        const auto& m = *static_cast<const so::ForceStatus_*>(data);
        const auto sequence = graph::parseFrameSequence(m.header().frame_id());
        if (!sequence) return;
        std::lock_guard lock(mutex);
        if (!recording) {
          recording = m.phase() == sonoservo_msgs::msg::ForceStatus_Constants::PHASE_TRACK;
          if (!recording) return;
        }
        samples.push_back({*sequence, graph::stampNanoseconds(m.header().stamp()), m.phase(), m.force(), m.desired()});
      });
  container.configureAll();
  container.activateAll();
  CommandStream stream(*peer);
  // The approach (a few mm at 5 mm/s), then the measured window.
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::lock_guard lock(mutex);
    if (recording) break;
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(o.seconds));
  std::vector<Sample> got;
  {
    std::lock_guard lock(mutex);
    got = samples;
    recording = false;
  }
  container.shutdownAll();
  Run run;
  run.rate = rate;
  if (got.size() < 2) {
    run.fault = "no force_status in tracking within 30 s";
    return run;
  }
  const double nominal_ms = 1e3 / rate;
  std::vector<double> periods, deviations;
  double sum_sq_force = 0;
  for (std::size_t i = 1; i < got.size(); ++i) {
    sum_sq_force += std::pow(got[i].force - got[i].desired, 2);
    if (got[i].phase != sonoservo_msgs::msg::ForceStatus_Constants::PHASE_TRACK) run.fault = "left tracking";
    const std::uint32_t step = got[i].sequence - got[i - 1].sequence;
    if (step != 1) {
      run.lost += step > 1 ? step - 1 : 0;
      continue;
    }
    const double p = 1e-6 * static_cast<double>(got[i].stamp_ns - got[i - 1].stamp_ns);
    periods.push_back(p);
    deviations.push_back(std::abs(p - nominal_ms));
  }
  run.periods = periods.size();
  double sum = 0;
  for (double p : periods) sum += p;
  run.mean_ms = sum / static_cast<double>(periods.size());
  double sq = 0;
  for (double p : periods) sq += (p - run.mean_ms) * (p - run.mean_ms);
  run.std_ms = std::sqrt(sq / static_cast<double>(periods.size()));
  run.p99_dev_ms = percentile(deviations, 0.99);
  run.max_dev_ms = *std::max_element(deviations.begin(), deviations.end());
  run.force_rms_error = std::sqrt(sum_sq_force / static_cast<double>(got.size() - 1));
  return run;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return text;
}

std::string loadavg() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Force-loop period jitter of the sim_robot component under force control (see the source header)."};
  app.add_option("--rates", o.rates, "robot rates, Hz (state_rate)")->delimiter(',')->check(CLI::Range(1.0, 10000.0));
  app.add_option("--seconds", o.seconds, "measured window per rate, s")->check(CLI::Range(0.5, 3600.0));
  app.add_option("--vendor", o.vendor, "fastdds or cyclonedds");
  app.add_option("--domain", o.domain, "DDS domain")->check(CLI::Range(0, 232));
  app.add_option("--scenario", o.scenario, "a scenario with contact:, force_sensor: and force:")
      ->check(CLI::ExistingFile);
  app.add_option("--json", o.json, "write the figures to this file");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<Run> runs;
    std::printf("%8s %9s %6s %10s %9s %10s %10s %12s\n", "rate Hz", "periods", "lost", "mean ms", "sd ms", "p99 dev ms",
                "max dev ms", "force rms N");
    for (double rate : o.rates) {
      const Run r = measure(o, rate);
      std::printf("%8.0f %9zu %6zu %10.4f %9.4f %10.4f %10.4f %12.4f %s\n", r.rate, r.periods, r.lost, r.mean_ms,
                  r.std_ms, r.p99_dev_ms, r.max_dev_ms, r.force_rms_error, r.fault.c_str());
      runs.push_back(r);
    }
    bool ok = true;
    for (const Run& r : runs) ok = ok && r.fault.empty();
    if (!o.json.empty()) {
      std::ofstream out(o.json);
      out << "{\n  \"benchmark\": \"bench_force_loop\",\n  \"date\": \"" << utcNow() << "\",\n  \"loadavg_at_end\": \""
          << loadavg() << "\",\n  \"vendor\": \"" << o.vendor << "\",\n  \"seconds\": " << number(o.seconds)
          << ",\n  \"runs\": [";
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const Run& r = runs[i];
        out << (i ? "," : "") << "\n    {\"rate_hz\": " << number(r.rate) << ", \"periods\": " << r.periods
            << ", \"lost\": " << r.lost << ", \"mean_period_ms\": " << number(r.mean_ms)
            << ", \"period_sd_ms\": " << number(r.std_ms) << ", \"p99_deviation_ms\": " << number(r.p99_dev_ms)
            << ", \"max_deviation_ms\": " << number(r.max_dev_ms)
            << ", \"force_rms_error_n\": " << number(r.force_rms_error) << ", \"fault\": \"" << r.fault << "\"}";
      }
      out << "\n  ]\n}\n";
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "bench_force_loop: " << e.what() << "\n";
    return 1;
  }
}
