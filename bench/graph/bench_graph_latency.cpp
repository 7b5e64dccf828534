// End-to-end latency of the servo graph: from the acquisition stamp of an image to the arrival of
// the robot command computed from it, with the real components (imaging, segmentation, estimation,
// servo, command_streamer, sim_robot) laid out as the shipped launch files lay them out
// (bringup/sim.launch.yaml: one container; bringup/sim_mixed.launch.yaml: perception, control and
// robot containers as separate processes, on each vendor, as shipped and swapped); the raw one-way
// DDS latency of the payloads that cross processes (image, normal field, twist; ping-pong with a
// child process, RTT / 2) in the same run; and the inter-arrival jitter of the 500 Hz and 1 kHz
// command streams.
//
// How a command is tied to its image: the servo stamps servo/cmd_twist with the image's acquisition
// stamp; the streamer (acceleration limits set out of reach here) holds that value, so the first
// rt/robot/cmd_twist sample equal to it is the "resulting command". Frames whose command equals the
// previous one are skipped (cannot be told apart). Both topics are read by an observer in this
// process, a DDS reader like the robot driver's, on the same host clock (system_clock).
//
//   bench_graph_latency [--graph FILE[:MODE]]... [--configs LIST] [--frames N] [--jitter-frames N] [--json FILE]
//                       ... (--help; CLI11)
#include <sonoservo/launch/child_process.hpp>
#include <sonoservo/launch/launch_file.hpp>
#include <sonoservo/runtime/component_registry.hpp>
#include <sonoservo/runtime/container.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/topic_tools.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace sonoservo::runtime;
using TwistMsg = geometry_msgs::msg::dds_::TwistStamped_;
using ImageMsg = sensor_msgs::msg::dds_::Image_;
using NormalsMsg = sonoservo_msgs::msg::dds_::NormalField_;
using TargetMsg = sonoservo_msgs::msg::dds_::ServoTarget_;
using PoseMsg = geometry_msgs::msg::dds_::PoseStamped_;
using ContourMsg = sonoservo_msgs::msg::dds_::Contour_;

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
double stampSeconds(const builtin_interfaces::msg::dds_::Time_& t) { return t.sec() + 1e-9 * t.nanosec(); }

struct Percentiles {
  double p50 = NAN, p99 = NAN, max = NAN;
  std::size_t n = 0;
};
Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  p.n = v.size();
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]; };
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.max = v.back();
  return p;
}

// ---- graph layout: the shipped launch files ------------------------------------------------

struct ContainerPlan {
  std::string name;
  Vendor vendor;
  std::vector<ComponentSpec> components;
  bool has(const std::string& type) const {
    return std::any_of(components.begin(), components.end(), [&](const ComponentSpec& c) { return c.type == type; });
  }
};

/// Which vendors a launch file's containers run on: as written, all on one vendor, or each flipped.
enum class VendorMode { Shipped, AllFastDds, AllCyclone, Swapped };
const char* modeName(VendorMode m) {
  switch (m) {
    case VendorMode::Shipped: return "shipped";
    case VendorMode::AllFastDds: return "fastdds";
    case VendorMode::AllCyclone: return "cyclonedds";
    case VendorMode::Swapped: return "swapped";
  }
  return "?";
}
VendorMode parseMode(const std::string& text) {
  for (auto m : {VendorMode::Shipped, VendorMode::AllFastDds, VendorMode::AllCyclone, VendorMode::Swapped})
    if (text == modeName(m)) return m;
  throw std::invalid_argument("vendor mode '" + text + "': expected shipped, fastdds, cyclonedds or swapped");
}
Vendor applyMode(Vendor shipped, VendorMode mode) {
  switch (mode) {
    case VendorMode::Shipped: return shipped;
    case VendorMode::AllFastDds: return Vendor::FastDds;
    case VendorMode::AllCyclone: return Vendor::CycloneDds;
    case VendorMode::Swapped: return shipped == Vendor::FastDds ? Vendor::CycloneDds : Vendor::FastDds;
  }
  return shipped;
}

/// One measured graph: a launch file (`--graph FILE[:MODE]`) run with a vendor mode.
struct GraphConfig {
  std::string launchFile;
  VendorMode mode = VendorMode::Shipped;
  /// "sim_mixed.launch.yaml: perception fast, control cyclone, robot fast" (containers in file order).
  std::string label() const {
    const auto launch = sonoservo::launch::loadLaunchFile(launchFile, {}, {});
    std::string text = std::filesystem::path(launchFile).filename().string() + ":";
    for (std::size_t k = 0; k < launch.containers.size(); ++k) {
      const auto& c = launch.containers[k];
      text += (k ? ", " : " ") + c.name + " " +
              (applyMode(parseVendor(c.vendor), mode) == Vendor::FastDds ? "fast" : "cyclone");
    }
    return text;
  }
};

GraphConfig parseGraph(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) return {text, VendorMode::Shipped};
  return {text.substr(0, colon), parseMode(text.substr(colon + 1))};
}

/// The default graphs (`--configs` indexes them): the demo's one container, and the three-container
/// mixed launch file on each vendor, as shipped, and with its vendors swapped.
std::vector<GraphConfig> defaultGraphs() {
  const std::string dir = SONOSERVO_BRINGUP_DIR;
  const std::string one = dir + "/sim.launch.yaml", mixed = dir + "/sim_mixed.launch.yaml";
  return {{one, VendorMode::Shipped},
          {mixed, VendorMode::AllFastDds},
          {mixed, VendorMode::AllCyclone},
          {mixed, VendorMode::Shipped},
          {mixed, VendorMode::Swapped}};
}

/// The launch file's containers, as `sonoservo launch` would run them, with the measurement's
/// scenario and domain, and two changes that make a command traceable to its image: the streamer's
/// acceleration limits out of reach (it forwards each servo command unchanged from its first
/// tick) and the command rate of the run (500 Hz or 1 kHz) at the streamer and the robot. The
/// container with the robot comes first, so the imaging component finds a probe pose at its first tick.
std::vector<ContainerPlan> plan(const GraphConfig& config, const std::string& scenario, int domain,
                                double commandRate) {
  sonoservo::launch::LaunchOverrides overrides;
  overrides.scenario = scenario;
  overrides.domain = domain;
  const auto launch = sonoservo::launch::loadLaunchFile(config.launchFile, overrides, {});
  std::vector<ContainerPlan> plans;
  for (const auto& c : launch.containers) {
    ContainerPlan p{c.name, applyMode(parseVendor(c.vendor), config.mode), {}};
    for (const auto& e : c.components) {
      ComponentSpec spec{e.type, e.name, YAML::Clone(e.parameters), e.realtime, YAML::Node()};
      if (e.type == "command_streamer") {
        spec.parameters["rate"] = commandRate;
        spec.parameters["max_linear_acceleration"] = 1e9;
        spec.parameters["max_angular_acceleration"] = 1e9;
      }
      if (e.type == "sim_robot") spec.parameters["command_rate"] = commandRate;
      p.components.push_back(std::move(spec));
    }
    plans.push_back(std::move(p));
  }
  std::stable_partition(plans.begin(), plans.end(), [](const ContainerPlan& p) { return p.has("sim_robot"); });
  return plans;
}

/// The container of a component type (the launch files hold each once).
const ContainerPlan& containerOf(const std::vector<ContainerPlan>& plans, const std::string& type) {
  for (const auto& p : plans)
    if (p.has(type)) return p;
  throw std::invalid_argument("the launch file has no " + type + " component");
}

volatile sig_atomic_t stopRequested = 0;
void onStop(int) { stopRequested = 1; }

/// Child process body: one container, active until SIGTERM.
[[noreturn]] void runContainer(const ContainerPlan& plan, int domain) {
  signal(SIGTERM, onStop);
  signal(SIGINT, onStop);
  int code = 0;
  try {
    ContainerOptions options;
    options.name = plan.name;
    options.transport.vendor = plan.vendor;
    options.transport.domain = domain;
    options.transport.participantName = plan.name;
    Container container(options);
    for (const auto& spec : plan.components) container.load(spec);
    container.configureAll();
    container.activateAll();
    while (!stopRequested) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    container.deactivateAll();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "container %s: %s\n", plan.name.c_str(), e.what());
    code = 1;
  }
  std::_Exit(code);
}

std::string selfPath;

/// Starts this executable afresh (fork + exec; a bare fork after the parent used Fast DDS inherits
/// its half-initialised singletons and never discovers anyone).
sonoservo::launch::ChildProcess spawnSelf(std::vector<std::string> args) {
  args.insert(args.begin(), selfPath);
  return sonoservo::launch::ChildProcess::spawn(args);
}

std::vector<sonoservo::launch::ChildProcess> startContainers(const GraphConfig& config, std::size_t count,
                                                             const std::string& scenario, int domain, double rate) {
  std::vector<sonoservo::launch::ChildProcess> children;
  for (std::size_t k = 0; k < count; ++k) {  // in plan() order: the robot's container first
    children.push_back(spawnSelf({"--child-container", config.launchFile, modeName(config.mode), std::to_string(k),
                                  std::to_string(domain), std::to_string(rate), scenario}));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  return children;
}

/// Control before the robot: reverse start order, each with SIGINT and a grace period.
void stopContainers(std::vector<sonoservo::launch::ChildProcess>& children) {
  for (auto it = children.rbegin(); it != children.rend(); ++it) it->stop(std::chrono::seconds(5));
}

// ---- observation --------------------------------------------------------------------------

struct Sample {
  double arrival = 0;  ///< s, system_clock
  double stamp = 0;    ///< s, header stamp
  std::array<double, 6> twist{};
};

std::array<double, 6> twistValues(const TwistMsg& m) {
  const auto& l = m.twist().linear();
  const auto& a = m.twist().angular();
  return {l.x(), l.y(), l.z(), a.x(), a.y(), a.z()};
}

bool sameTwist(const std::array<double, 6>& a, const std::array<double, 6>& b) {
  for (int i = 0; i < 6; ++i)
    if (std::abs(a[i] - b[i]) > 1e-12 + 1e-9 * std::max(std::abs(a[i]), std::abs(b[i]))) return false;
  return true;
}

class Observer {
 public:
  Observer(Transport& transport, double commandRate) {
    servo_ = transport.createReader(
        "rt/servo/cmd_twist", messageType<TwistMsg>(), qos::stream(),
        [this](void* s, const SampleMeta&) { record(servoCommands_, *static_cast<TwistMsg*>(s)); });
    robot_ = transport.createReader(
        "rt/robot/cmd_twist", messageType<TwistMsg>(), qos::command(commandRate),
        [this](void* s, const SampleMeta&) { record(robotCommands_, *static_cast<TwistMsg*>(s)); });
    // Stage arrivals (arrival - acquisition stamp): the image's pose (sent right after rendering)
    // and the normal field (after segmentation and estimation).
    pose_ = transport.createReader(
        "rt/probe/pose", messageType<PoseMsg>(), qos::stream(),
        [this](void* s, const SampleMeta&) { stage(imaged_, static_cast<PoseMsg*>(s)->header().stamp()); });
    if (!std::getenv("BENCH_NO_CONTOUR_STAGE"))
      contours_ = transport.createReader(
          "rt/segmentation/contour", messageType<ContourMsg>(), qos::stream(),
          [this](void* s, const SampleMeta&) { stage(segmented_, static_cast<ContourMsg*>(s)->header().stamp()); });
    normals_ = transport.createReader(
        "rt/estimation/normals", messageType<NormalsMsg>(), qos::stream(),
        [this](void* s, const SampleMeta&) { stage(estimated_, static_cast<NormalsMsg*>(s)->header().stamp()); });
  }
  std::vector<double> imagedMs() {
    std::lock_guard lock(mutex_);
    return imaged_;
  }
  std::vector<double> estimatedMs() {
    std::lock_guard lock(mutex_);
    return estimated_;
  }
  std::vector<double> segmentedMs() {
    std::lock_guard lock(mutex_);
    return segmented_;
  }
  std::size_t servoCount() {
    std::lock_guard lock(mutex_);
    return servoCommands_.size();
  }
  std::vector<Sample> servoCommands() {
    std::lock_guard lock(mutex_);
    return servoCommands_;
  }
  std::vector<Sample> robotCommands() {
    std::lock_guard lock(mutex_);
    return robotCommands_;
  }

 private:
  void record(std::vector<Sample>& into, const TwistMsg& m) {
    const double now = wallSeconds();
    std::lock_guard lock(mutex_);
    into.push_back({now, stampSeconds(m.header().stamp()), twistValues(m)});
  }
  void stage(std::vector<double>& into, const builtin_interfaces::msg::dds_::Time_& stamp) {
    const double ms = 1e3 * (wallSeconds() - stampSeconds(stamp));
    std::lock_guard lock(mutex_);
    into.push_back(ms);
  }
  std::mutex mutex_;
  std::vector<Sample> servoCommands_, robotCommands_;
  std::vector<double> imaged_, segmented_, estimated_;
  std::unique_ptr<RawReader> servo_, robot_, pose_, contours_, normals_;
};

struct Matched {
  std::vector<double> latencyMs;
  int distinguishable = 0, unmatched = 0;
};

/// For each servo command that differs from the previous one: the first robot command with the
/// same value arriving after the image stamp and before the next distinguishable command.
Matched matchCommands(const std::vector<Sample>& servo, std::vector<Sample> robot, int skipFrames) {
  std::sort(robot.begin(), robot.end(), [](const Sample& a, const Sample& b) { return a.arrival < b.arrival; });
  Matched out;
  for (std::size_t k = static_cast<std::size_t>(skipFrames); k < servo.size(); ++k) {
    if (k > 0 && sameTwist(servo[k].twist, servo[k - 1].twist)) continue;
    ++out.distinguishable;
    const double until = k + 1 < servo.size() ? servo[k + 1].arrival + 0.04 : servo[k].arrival + 0.1;
    auto first = std::lower_bound(robot.begin(), robot.end(), servo[k].stamp,
                                  [](const Sample& r, double t) { return r.arrival < t; });
    bool found = false;
    for (auto it = first; it != robot.end() && it->arrival <= until; ++it)
      if (sameTwist(it->twist, servo[k].twist)) {
        out.latencyMs.push_back(1e3 * (it->arrival - servo[k].stamp));
        found = true;
        break;
      }
    if (!found) ++out.unmatched;
  }
  return out;
}

struct Jitter {
  double rateHz = 0, meanPeriodMs = 0, stdMs = 0, p99DevMs = 0, maxDevMs = 0;
};
Jitter jitterOf(std::vector<Sample> robot, double commandRate) {
  Jitter j;
  std::sort(robot.begin(), robot.end(), [](const Sample& a, const Sample& b) { return a.arrival < b.arrival; });
  if (robot.size() < 3) return j;
  std::vector<double> periods, deviations;
  for (std::size_t i = 1; i < robot.size(); ++i) periods.push_back(1e3 * (robot[i].arrival - robot[i - 1].arrival));
  double sum = 0, sq = 0;
  for (double p : periods) sum += p;
  j.meanPeriodMs = sum / static_cast<double>(periods.size());
  for (double p : periods) {
    sq += (p - j.meanPeriodMs) * (p - j.meanPeriodMs);
    deviations.push_back(std::abs(p - 1e3 / commandRate));
  }
  j.stdMs = std::sqrt(sq / static_cast<double>(periods.size()));
  j.rateHz = 1e3 / j.meanPeriodMs;
  const auto d = percentiles(deviations);
  j.p99DevMs = d.p99;
  j.maxDevMs = d.max;
  return j;
}

struct RunResult {
  std::string label;
  std::size_t containers = 0;
  double commandRate = 0;
  Percentiles latency, imaged, segmented, estimated, servoed;
  Matched matched;
  Jitter jitter;
  std::size_t frames = 0;
};

void publishTarget(RawWriter& writer, const YAML::Node& scenario) {
  TargetMsg target;
  target.target_id(0);
  target.has_pose(true);
  const auto pose = scenario["targets"][0]["pose"].as<std::vector<double>>();
  // The servo captures s* from this pose (exact section), as the simulated loop does.
  const double angle = std::sqrt(pose[3] * pose[3] + pose[4] * pose[4] + pose[5] * pose[5]);
  const double s = angle > 0 ? std::sin(angle / 2) / angle : 0.5;
  target.pose().position().x(pose[0]);
  target.pose().position().y(pose[1]);
  target.pose().position().z(pose[2]);
  target.pose().orientation().x(pose[3] * s);
  target.pose().orientation().y(pose[4] * s);
  target.pose().orientation().z(pose[5] * s);
  target.pose().orientation().w(std::cos(angle / 2));
  target.tolerance(1e-15);  // never reached: the graph keeps servoing for the whole measurement
  writer.write(&target);
}

RunResult runGraph(const GraphConfig& config, const std::string& scenarioFile, const YAML::Node& scenario, int domain,
                   double commandRate, int frames) {
  const auto plans = plan(config, scenarioFile, domain, commandRate);
  auto children = startContainers(config, plans.size(), scenarioFile, domain, commandRate);
  TransportOptions options;
  options.vendor = containerOf(plans, "sim_robot").vendor;  // the observer stands in for the robot's driver
  options.domain = domain;
  options.participantName = "latency_observer";
  RunResult result;
  result.label = config.label();
  result.containers = plans.size();
  result.commandRate = commandRate;
  {
    auto transport = makeTransport(options);
    Observer observer(*transport, commandRate);
    auto targets = transport->createWriter("rt/servo/target", messageType<TargetMsg>(), qos::latched());
    publishTarget(*targets, scenario);
    const double deadline = wallSeconds() + frames / 25.0 + 30.0;
    while (observer.servoCount() < static_cast<std::size_t>(frames) && wallSeconds() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto servo = observer.servoCommands();
    const auto robot = observer.robotCommands();
    result.frames = servo.size();
    result.matched = matchCommands(servo, robot, 10);  // the first frames include discovery
    result.latency = percentiles(result.matched.latencyMs);
    result.imaged = percentiles(observer.imagedMs());
    result.estimated = percentiles(observer.estimatedMs());
    result.segmented = percentiles(observer.segmentedMs());
    std::vector<double> servoed;
    for (const auto& c : servo) servoed.push_back(1e3 * (c.arrival - c.stamp));
    result.servoed = percentiles(servoed);
    // Jitter over the steady part of the stream (after the first servo command).
    std::vector<Sample> steady;
    for (const auto& r : robot)
      if (!servo.empty() && r.arrival > servo.front().arrival + 1.0) steady.push_back(r);
    result.jitter = jitterOf(steady, commandRate);
  }
  stopContainers(children);
  return result;
}

// ---- raw transport: ping-pong with a child process ------------------------------------------

template <class T>
T rawPayload();
template <>
TwistMsg rawPayload<TwistMsg>() {
  return TwistMsg();
}
template <>
ImageMsg rawPayload<ImageMsg>() {
  ImageMsg m;
  m.width(640);
  m.height(480);
  m.encoding("mono8");
  m.step(640);
  m.data().assign(640 * 480, 128);
  return m;
}
template <>
NormalsMsg rawPayload<NormalsMsg>() {
  NormalsMsg m;
  m.normals().resize(400);
  m.points().resize(400);
  return m;
}

template <class T>
void echo(Transport& transport, const std::string& name, std::vector<std::unique_ptr<RawReader>>& readers,
          std::vector<std::unique_ptr<RawWriter>>& writers) {
  writers.push_back(transport.createWriter("rt/bench/pong_" + name, messageType<T>(), qos::stream()));
  RawWriter* back = writers.back().get();
  readers.push_back(transport.createReader("rt/bench/ping_" + name, messageType<T>(), qos::stream(),
                                           [back](void* s, const SampleMeta&) { back->write(s); }));
}

[[noreturn]] void runPong(Vendor vendor, int domain) {
  TransportOptions options;
  options.vendor = vendor;
  options.domain = domain;
  options.participantName = "latency_pong";
  {
    auto transport = makeTransport(options);
    std::vector<std::unique_ptr<RawReader>> readers;
    std::vector<std::unique_ptr<RawWriter>> writers;
    echo<TwistMsg>(*transport, "twist", readers, writers);
    echo<ImageMsg>(*transport, "image", readers, writers);
    echo<NormalsMsg>(*transport, "normals", readers, writers);
    signal(SIGTERM, onStop);
    signal(SIGINT, onStop);
    while (!stopRequested) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::_Exit(0);
}

int rawGapMs = 2;  ///< pause between ping-pong rounds (--raw-gap-ms; the graph sends every 40 ms)

template <class T>
Percentiles pingPong(Transport& transport, const std::string& name, int iterations) {
  std::mutex mutex;
  std::condition_variable arrived;
  int32_t last = -1;
  auto reader =
      transport.createReader("rt/bench/pong_" + name, messageType<T>(), qos::stream(), [&](void* s, const SampleMeta&) {
        {
          std::lock_guard lock(mutex);
          last = static_cast<T*>(s)->header().stamp().sec();
        }
        arrived.notify_one();
      });
  auto writer = transport.createWriter("rt/bench/ping_" + name, messageType<T>(), qos::stream());
  for (int i = 0; i < 400 && (writer->matchedReaders() < 1 || reader->matchedWriters() < 1); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  T sample = rawPayload<T>();
  std::vector<double> oneWayMs;
  for (int32_t seq = 1; seq <= iterations + 20; ++seq) {
    sample.header().stamp().sec(seq);
    const auto start = std::chrono::steady_clock::now();
    writer->write(&sample);
    std::unique_lock lock(mutex);
    const bool ok = arrived.wait_for(lock, std::chrono::seconds(2), [&] { return last >= seq; });
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 2;
    if (ok && seq > 20) oneWayMs.push_back(ms);  // the first round trips include matching
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::milliseconds(rawGapMs));
  }
  return percentiles(oneWayMs);
}

struct RawHop {
  std::string payload;
  Vendor from, to;
  Percentiles oneWay;
};

RawHop measureHop(const std::string& payload, Vendor from, Vendor to, int domain, int iterations) {
  auto child = spawnSelf({"--child-pong", std::string(vendorName(to)), std::to_string(domain)});
  RawHop hop{payload, from, to, {}};
  {
    TransportOptions options;
    options.vendor = from;
    options.domain = domain;
    options.participantName = "latency_ping";
    auto transport = makeTransport(options);
    if (payload == "image")
      hop.oneWay = pingPong<ImageMsg>(*transport, "image", iterations);
    else if (payload == "normals")
      hop.oneWay = pingPong<NormalsMsg>(*transport, "normals", iterations);
    else
      hop.oneWay = pingPong<TwistMsg>(*transport, "twist", iterations);
  }
  child.stop(std::chrono::seconds(5));
  return hop;
}

// ---- report ---------------------------------------------------------------------------------

std::string vendorShort(Vendor v) { return v == Vendor::FastDds ? "fast" : "cyclone"; }

struct Options {
  int frames =
      1150;  ///< images per graph: ~8 % give a command equal to the previous one (not timed), so >= 1000 latencies
  int jitterFrames = 250;
  std::string scenario;
  int domain = 120;
  std::string json;
  std::vector<std::string> graphs;  ///< `--graph FILE[:MODE]`; empty: defaultGraphs()
  std::vector<int> configs;         ///< indexes into the graphs; empty: all
  bool raw = true, rawOnly = false;
  int rawIterations = 0;  ///< 0: 300 for images, 1000 for the small payloads
};

// The command line (CLI11, as the `sonoservo` command). Exits 0 after --help, 2 on a bad option.
Options parseOptions(int argc, char** argv) {
  Options o;
  CLI::App app{
      "End-to-end latency of the component graph (image acquisition -> command at the robot), per graph\n"
      "layout, plus raw one-way DDS latency of each hop's payload.\n"
      "Graphs: the shipped launch files (--graph FILE[:MODE], MODE shipped | fastdds | cyclonedds | swapped:\n"
      "the containers' vendors as written, all on one vendor, or each flipped). Default, as --configs indexes it:\n"
      "  0 bringup/sim.launch.yaml (one container: in-process delivery), bringup/sim_mixed.launch.yaml\n"
      "  (perception, control, robot containers) 1 all Fast DDS, 2 all Cyclone DDS, 3 as shipped (control\n"
      "  on Cyclone), 4 swapped (perception and robot on Cyclone). --scenario replaces the launch file's\n"
      "  scenario; 1 kHz jitter runs for the multi-container ones.\n"
      "Frames whose command equals the previous one cannot be timed and are skipped (about 8 %):\n"
      "the default 1150 images give at least 1000 latency samples per graph.\n"
      "Environment: BENCH_NO_CONTOUR_STAGE=1 leaves the observer's contour reader out.\n"
      "Real-time: about (frames * configs + jitter-frames * 4) / 25 s plus start-up.",
      "bench_graph_latency"};
  app.add_option("--frames", o.frames, "images per graph")->capture_default_str()->check(CLI::Range(1, 1000000));
  app.add_option("--jitter-frames", o.jitterFrames, "images per 1 kHz jitter run (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  app.add_option("--scenario", o.scenario, "scenario file (default: bringup/scenarios/ellipsoid_model_l1.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--graph", o.graphs, "a launch file to measure, FILE[:MODE] (repeatable; default: see above)");
  app.add_option("--configs", o.configs, "which of the graphs to run, e.g. 0,1,2,3,4 (default: all)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  bool no_raw = false, raw_only = false;
  auto* no_raw_flag = app.add_flag("--no-raw", no_raw, "skip the raw per-hop latencies");
  app.add_flag("--raw-only", raw_only, "only the raw per-hop latencies")->excludes(no_raw_flag);
  app.add_option("--raw-gap-ms", rawGapMs, "pause between ping-pong rounds (ms)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--raw-iterations", o.rawIterations, "ping-pong rounds per hop (0: 300 for images, 1000 otherwise)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--domain", o.domain, "first DDS domain (one more per run)")
      ->capture_default_str()
      ->check(CLI::Range(0, 230));
  app.add_option("--json", o.json,
                 "writes every figure (runs with stage times and command-stream jitter, raw hops, "
                 "p99 verdicts) for bench/results and tools/bench_tables.py");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
  o.raw = !no_raw;
  o.rawOnly = raw_only;
  if (o.scenario.empty()) o.scenario = SONOSERVO_DEFAULT_SCENARIO;
  return o;
}

/// The scenario with a tolerance that is never reached and a horizon past the measurement, so the
/// graph servos (and the command changes) on every frame of the run.
std::string measurementScenario(const std::string& file, int frames, YAML::Node& node) {
  node = YAML::LoadFile(file);
  if (node["phantom"] && node["phantom"].IsScalar()) {
    const std::string dir = file.substr(0, file.find_last_of('/') + 1);
    const std::string phantom = node["phantom"].as<std::string>();
    if (!phantom.empty() && phantom[0] != '/') node["phantom"] = dir + phantom;
  }
  node["control"]["tolerance"] = 1e-15;
  node["control"]["max_iterations"] = frames * 2 + 500;
  const std::string out = "/tmp/bench_graph_latency_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(out) << node;
  return out;
}

void printRun(const RunResult& r) {
  std::printf(
      "  stages (p50/p99 ms after the acquisition stamp, as seen by the observer): image+pose out %.3f/%.3f, "
      "contour %.3f/%.3f, normals %.3f/%.3f, servo command %.3f/%.3f\n",
      r.imaged.p50, r.imaged.p99, r.segmented.p50, r.segmented.p99, r.estimated.p50, r.estimated.p99, r.servoed.p50,
      r.servoed.p99);
  std::printf(
      "%-66s %6.0f Hz  frames %5zu  matched %5zu/%-5d  p50 %7.3f  p99 %7.3f  max %7.3f ms | stream %7.1f Hz  sd %.3f  "
      "p99|dev| %.3f  max|dev| %.3f ms\n",
      r.label.c_str(), r.commandRate, r.frames, r.latency.n, r.matched.distinguishable, r.latency.p50, r.latency.p99,
      r.latency.max, r.jitter.rateHz, r.jitter.stdMs, r.jitter.p99DevMs, r.jitter.maxDevMs);
}

/// The p99 target of one multi-process graph (see main).
struct Verdict {
  std::string label;
  double p99, raw, inProcessP99, target;
};

/// JSON numbers: NaN (no sample) is written as null, which JSON can carry.
std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string percentilesJson(const Percentiles& p) {
  return "{\"p50_ms\": " + number(p.p50) + ", \"p99_ms\": " + number(p.p99) + ", \"max_ms\": " + number(p.max) +
         ", \"n\": " + std::to_string(p.n) + "}";
}

/// Everything the run measured, for bench/results and tools/bench_tables.py (tables of docs/benchmarks.md).
void writeJson(std::ostream& json, const Options& options, const std::vector<RunResult>& runs,
               const std::vector<RawHop>& hops, const std::vector<Verdict>& verdicts) {
  // When and under what load: the figures depend on what else runs on the machine.
  std::string loadAverage;
  std::getline(std::ifstream("/proc/loadavg"), loadAverage);
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  json << "{\"benchmark\": \"bench_graph_latency\", \"date\": \"" << date << "\", \"loadavg_at_end\": \""
       << loadAverage.substr(0, loadAverage.find(' ', loadAverage.find(' ', loadAverage.find(' ') + 1) + 1))
       << "\", \"frames\": " << options.frames << ", \"jitter_frames\": " << options.jitterFrames << ", \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    json << (i ? ",\n  " : "\n  ") << "{\"label\": \"" << r.label << "\", \"containers\": " << r.containers
         << ", \"rate\": " << number(r.commandRate) << ", \"frames\": " << r.frames << ", \"matched\": " << r.latency.n
         << ", \"p50_ms\": " << number(r.latency.p50) << ", \"p99_ms\": " << number(r.latency.p99)
         << ", \"max_ms\": " << number(r.latency.max) << ", \"stages\": {\"imaged\": " << percentilesJson(r.imaged)
         << ", \"segmented\": " << percentilesJson(r.segmented) << ", \"estimated\": " << percentilesJson(r.estimated)
         << ", \"servoed\": " << percentilesJson(r.servoed) << "}"
         << ", \"stream_hz\": " << number(r.jitter.rateHz) << ", \"jitter_sd_ms\": " << number(r.jitter.stdMs)
         << ", \"jitter_p99_dev_ms\": " << number(r.jitter.p99DevMs)
         << ", \"jitter_max_dev_ms\": " << number(r.jitter.maxDevMs) << "}";
  }
  json << "],\n \"raw\": [";
  for (std::size_t i = 0; i < hops.size(); ++i) {
    const auto& h = hops[i];
    json << (i ? ",\n  " : "\n  ") << "{\"payload\": \"" << h.payload << "\", \"from\": \"" << vendorShort(h.from)
         << "\", \"to\": \"" << vendorShort(h.to) << "\", \"one_way\": " << percentilesJson(h.oneWay) << "}";
  }
  json << "],\n \"verdicts\": [";
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const auto& v = verdicts[i];
    json << (i ? ",\n  " : "\n  ") << "{\"label\": \"" << v.label << "\", \"p99_ms\": " << number(v.p99)
         << ", \"raw_p99_ms\": " << number(v.raw) << ", \"in_process_p99_ms\": " << number(v.inProcessP99)
         << ", \"target_ms\": " << number(v.target) << "}";
  }
  json << "]}\n";
}

}  // namespace

/// The graphs of this run: --graph or the defaults, narrowed by --configs.
std::vector<GraphConfig> selectedGraphs(const Options& options) {
  std::vector<GraphConfig> all;
  for (const auto& g : options.graphs) all.push_back(parseGraph(g));
  if (all.empty()) all = defaultGraphs();
  if (options.configs.empty()) return all;
  std::vector<GraphConfig> chosen;
  for (int i : options.configs) {
    if (i >= static_cast<int>(all.size()))
      throw std::invalid_argument("--configs " + std::to_string(i) + ": there are " + std::to_string(all.size()) +
                                  " graphs");
    chosen.push_back(all[static_cast<std::size_t>(i)]);
  }
  return chosen;
}

int main(int argc, char** argv) {
  {
    std::error_code error;
    selfPath = std::filesystem::read_symlink("/proc/self/exe", error).string();
  }
  // --child-container FILE MODE INDEX DOMAIN RATE SCENARIO
  if (argc == 8 && std::strcmp(argv[1], "--child-container") == 0) {
    const GraphConfig config{argv[2], parseMode(argv[3])};
    const auto plans = plan(config, argv[7], std::stoi(argv[5]), std::stod(argv[6]));
    runContainer(plans.at(std::stoul(argv[4])), std::stoi(argv[5]));
  }
  if (argc == 4 && std::strcmp(argv[1], "--child-pong") == 0) runPong(parseVendor(argv[2]), std::stoi(argv[3]));
  Options options;
  std::vector<GraphConfig> graphs;
  try {
    options = parseOptions(argc, argv);
    graphs = selectedGraphs(options);
    for (const auto& g : graphs) plan(g, SONOSERVO_DEFAULT_SCENARIO, 0, 500.0);  // a bad launch file fails here
  } catch (const std::exception& e) {
    std::cerr << "bench_graph_latency: " << e.what() << "\n";
    return 2;
  }
  YAML::Node scenario;
  const std::string scenarioFile =
      measurementScenario(options.scenario, std::max(options.frames, options.jitterFrames), scenario);
  const Vendor F = Vendor::FastDds, C = Vendor::CycloneDds;
  std::vector<RunResult> runs;
  int domain = options.domain;
  for (const auto& g : graphs) {
    if (options.rawOnly) break;
    runs.push_back(runGraph(g, scenarioFile, scenario, domain++, 500.0, options.frames));
    printRun(runs.back());
  }
  for (const auto& g : graphs) {
    if (options.jitterFrames <= 0 || options.rawOnly || plan(g, scenarioFile, domain, 1000.0).size() < 2) continue;
    runs.push_back(runGraph(g, scenarioFile, scenario, domain++, 1000.0, options.jitterFrames));
    printRun(runs.back());
  }
  // Raw one-way latency of each cross-process hop's payload, in the vendor pairs the graphs use.
  std::vector<RawHop> hops;
  if (options.raw)
    for (auto [from, to] : {std::pair{F, F}, std::pair{C, C}, std::pair{F, C}, std::pair{C, F}})
      for (const char* payload : {"image", "normals", "twist"}) {
        const int n = options.rawIterations > 0 ? options.rawIterations : payload == std::string("image") ? 300 : 1000;
        hops.push_back(measureHop(payload, from, to, domain++, n));
        const auto& h = hops.back();
        std::printf("raw %-8s %-7s -> %-7s one-way p50 %7.3f  p99 %7.3f  max %7.3f ms (n=%zu)\n", h.payload.c_str(),
                    vendorShort(h.from).c_str(), vendorShort(h.to).c_str(), h.oneWay.p50, h.oneWay.p99, h.oneWay.max,
                    h.oneWay.n);
      }
  auto hop = [&](const std::string& payload, Vendor from, Vendor to) {
    for (const auto& h : hops)
      if (h.payload == payload && h.from == from && h.to == to) return h.oneWay;
    return Percentiles{};
  };
  // Target: p99(graph) <= p99(raw hops) + p99(one process) + 2 ms; plus half a command period for
  // the streamer's tick, which the one-process figure already contains. The raw hops are those the
  // graph's layout sends between processes: image (imaging -> segmentation), normals (estimation ->
  // servo), and the twist from the streamer to the observer (always another process).
  std::vector<Verdict> verdicts;
  const RunResult* inProcess = nullptr;
  for (const auto& r : runs)
    if (r.containers == 1 && r.commandRate == 500.0 && !inProcess) inProcess = &r;
  if (!hops.empty()) {
    std::printf("\n%-66s %10s %10s %12s %10s %s\n", "graph (500 Hz)", "p99 ms", "raw p99", "target p99", "ratio",
                "verdict");
    for (const auto& g : graphs) {
      const std::string label = g.label();
      const auto found = std::find_if(runs.begin(), runs.end(), [&](const RunResult& r) {
        return r.label == label && r.commandRate == 500.0 && r.containers > 1;
      });
      if (!inProcess || found == runs.end()) continue;
      const auto plans = plan(g, scenarioFile, 0, 500.0);
      const auto& imaging = containerOf(plans, "imaging");
      const auto& segmentation = containerOf(plans, "segmentation");
      const auto& estimation = containerOf(plans, "estimation");
      const auto& servo = containerOf(plans, "servo");
      const auto& streamer = containerOf(plans, "command_streamer");
      double raw = hop("twist", streamer.vendor, containerOf(plans, "sim_robot").vendor).p99;
      if (imaging.name != segmentation.name) raw += hop("image", imaging.vendor, segmentation.vendor).p99;
      if (estimation.name != servo.name) raw += hop("normals", estimation.vendor, servo.vendor).p99;
      const Verdict v{found->label, found->latency.p99, raw, inProcess->latency.p99,
                      raw + inProcess->latency.p99 + 2.0};
      std::printf("%-66s %10.3f %10.3f %12.3f %10.2f %s\n", v.label.c_str(), v.p99, v.raw, v.target,
                  v.p99 / (v.raw + v.inProcessP99), v.p99 <= v.target ? "within target" : "OVER target");
      verdicts.push_back(v);
    }
  }
  if (!options.json.empty()) {
    std::ofstream out(options.json);
    writeJson(out, options, runs, hops, verdicts);
    if (!out) {
      std::cerr << "bench_graph_latency: cannot write " << options.json << "\n";
      return 1;
    }
  }
  std::remove(scenarioFile.c_str());
  return 0;
}
