// `sonoservo record` and `sonoservo play` against running graphs, checked by independent decoders:
// the ecosystem's own MCAP and CDR libraries (tests/node, @mcap/core + @foxglove/rosmsg2-serialization)
// read what we record, and what they write plays back into the graph.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sonoservo/mcap/reader.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/qos.hpp>
#include <sonoservo/test/test_domain.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <cstring>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "../dds/typed_probe.hpp"
#include "../graph/graph_process_support.hpp"

namespace sonoservo {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using graph_test::freshDir;
using graph_test::runLogged;
using graph_test::slurp;

const std::string kExe = SONOSERVO_EXECUTABLE;
const std::string kNode = SONOSERVO_NODE;
const fs::path kNodeTools = SONOSERVO_NODE_TOOLS;

/// `sonoservo ARGS` in the background, interrupted at the end of its scope.
struct Background : graph_test::Background {
  Background(const std::vector<std::string>& args, const fs::path& log) : graph_test::Background(kExe, args, log) {}
};

int node(const std::vector<std::string>& args, const fs::path& out) {
  if (!fs::exists(kNodeTools / "node_modules" / "@mcap" / "core"))
    ADD_FAILURE() << "tests/node has no node_modules: run tools/setup/install-node-tools.sh";
  return runLogged(kNode, args, out);
}

struct OwnRead {
  mcap::ReadReport report;
  std::map<std::string, std::vector<std::uint64_t>> logTimes;  // per topic
  std::vector<std::uint32_t> contourSequences;
};

/// Our own reader over the same file, decoding the contours (reliable stream) to check for gaps.
OwnRead readOwn(const fs::path& file) {
  OwnRead out;
  mcap::ReadHandler h;
  const auto& contourType = runtime::messageType<sonoservo_msgs::msg::dds_::Contour_>();
  auto typed = contourType.createTypeSupport();
  void* scratch = typed->createData();
  h.onMessage = [&](const mcap::MessageView& m, const mcap::Channel& c) {
    out.logTimes[c.topic].push_back(m.logTime);
    if (c.topic == "/segmentation/contour") {
      eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
      std::memcpy(payload.data, m.data.data(), m.data.size());
      payload.length = static_cast<std::uint32_t>(m.data.size());
      if (typed->deserialize(&payload, scratch))
        out.contourSequences.push_back(static_cast<sonoservo_msgs::msg::dds_::Contour_*>(scratch)->frame_sequence());
    }
    return true;
  };
  out.report = mcap::readMcap(file.string(), h);
  typed->deleteData(scratch);
  return out;
}

double rateOf(const std::vector<std::uint64_t>& times) {
  if (times.size() < 2) return 0.0;
  return static_cast<double>(times.size() - 1) / (static_cast<double>(times.back() - times.front()) * 1e-9);
}

class RecordGraph : public ::testing::TestWithParam<std::string> {};

// A mixed graph (perception and robot on Fast DDS, control on Cyclone DDS) recorded by either vendor;
// the ecosystem's decoders read every message, the rates are the graph's, nothing reliable is missing.
TEST_P(RecordGraph, EcosystemDecodersReadEveryMessage) {
  const std::string vendor = GetParam();
  const fs::path dir = freshDir("record_" + vendor);
  const std::string domain = std::to_string(test::testDomain(vendor == "fastdds" ? 80 : 81));
  const std::string scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_long_running.yaml";
  Background graph({"launch", std::string(SONOSERVO_BRINGUP_DIR) + "/sim_mixed.launch.yaml", "--scenario", scenario,
                    "--domain", domain, "--out", (dir / "graph").string(), "--no-plots"},
                   dir / "graph.log");
  const fs::path file = dir / "graph.mcap";
  ASSERT_EQ(runLogged(kExe,
                      {"record", "--all", "--vendor", vendor, "--domain", domain, "--duration", "8", "-o",
                       file.string(), "--quiet"},
                      dir / "record.log"),
            0)
      << slurp(dir / "record.log");
  ASSERT_EQ(node({(kNodeTools / "decode_recording.mjs").string(), file.string()}, dir / "decoded.json"), 0)
      << slurp(dir / "decoded.json").substr(0, 4000);
  const auto decoded = nlohmann::json::parse(slurp(dir / "decoded.json"));
  EXPECT_EQ(decoded["profile"], "ros2");
  EXPECT_TRUE(decoded["problems"].empty()) << decoded["problems"].dump();
  const auto own = readOwn(file);
  ASSERT_FALSE(own.report.error) << own.report.error->what();
  EXPECT_TRUE(own.report.complete);
  EXPECT_EQ(decoded["messages"].get<std::uint64_t>(), own.report.messages);
  EXPECT_EQ(decoded["indexed_messages"].get<std::uint64_t>(), own.report.messages);
  const std::map<std::string, std::string> expected{{"/probe/image", "sensor_msgs/msg/Image"},
                                                    {"/robot/cmd_twist", "geometry_msgs/msg/TwistStamped"},
                                                    {"/robot/state", "sonoservo_msgs/msg/RobotState"},
                                                    {"/segmentation/contour", "sonoservo_msgs/msg/Contour"},
                                                    {"/estimation/normals", "sonoservo_msgs/msg/NormalField"},
                                                    {"/servo/features", "sonoservo_msgs/msg/ServoFeatures"},
                                                    {"/probe/geometry", "sonoservo_msgs/msg/ImageGeometry"}};
  for (const auto& [topic, type] : expected) {
    ASSERT_TRUE(decoded["topics"].contains(topic)) << topic << "\n" << slurp(dir / "record.log");
    EXPECT_EQ(decoded["topics"][topic]["schema"], type) << topic;
    EXPECT_GT(decoded["topics"][topic]["count"].get<int>(), 0) << topic;
  }
  // The latched geometry arrived (transient local), decoded by the independent reader.
  EXPECT_GT(decoded["topics"]["/probe/geometry"]["first"]["width_px"].get<int>(), 0);
  // Rates as recorded (log_time = receive time): 500 Hz commands, 25 Hz images, over ~7 s.
  EXPECT_NEAR(rateOf(own.logTimes.at("/robot/cmd_twist")), 500.0, 25.0);
  EXPECT_NEAR(rateOf(own.logTimes.at("/probe/image")), 25.0, 2.5);
  // The reliable contour stream has no gap from its first recorded frame to its last.
  ASSERT_GT(own.contourSequences.size(), 100u);
  for (std::size_t i = 1; i < own.contourSequences.size(); ++i)
    ASSERT_EQ(own.contourSequences[i], own.contourSequences[i - 1] + 1) << "gap at " << i;
  EXPECT_NE(slurp(dir / "record.log").find("/robot/cmd_twist  [geometry_msgs/msg/TwistStamped]"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Vendors, RecordGraph, ::testing::Values("fastdds", "cyclonedds"),
                         [](const auto& info) { return info.param; });

// A full disk, for real, at the command line: `record` under a 3 MB file-size limit (ulimit -f, the
// kernel refuses the write with EFBIG) stops with exit status 1 and says why, and what it leaves is
// a valid MCAP up to its last complete chunk, read by the ecosystem's decoders.
TEST(RecordGraphLimits, FullDiskLeavesAValidFile) {
  const fs::path dir = freshDir("record_full");
  const std::string domain = std::to_string(test::testDomain(80));
  const std::string scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_long_running.yaml";
  Background graph({"launch", std::string(SONOSERVO_BRINGUP_DIR) + "/sim_mixed.launch.yaml", "--scenario", scenario,
                    "--domain", domain, "--out", (dir / "graph").string(), "--no-plots"},
                   dir / "graph.log");
  const fs::path file = dir / "full.mcap";
  // 1 MiB chunks: the limit falls inside the third or fourth.
  const std::string command = "ulimit -f 3000; exec '" + kExe + "' record --all --domain " + domain +
                              " --duration 30 --chunk-size 1 --compression none -o '" + file.string() + "' --quiet";
  const int status = runLogged("/bin/bash", {"-c", command}, dir / "record.log");
  const std::string log = slurp(dir / "record.log");
  EXPECT_EQ(status, 1) << log;
  EXPECT_NE(log.find("recording stopped: the file was closed after its last complete chunk"), std::string::npos) << log;
  EXPECT_LE(fs::file_size(file), 3000u * 1024u);
  const auto own = readOwn(file);
  EXPECT_FALSE(own.report.error) << own.report.error->what();
  EXPECT_TRUE(own.report.complete);
  EXPECT_GT(own.report.messages, 100u);  // ~2.7 MB of 300 kB images and small messages (about 300 measured)
  ASSERT_EQ(node({(kNodeTools / "decode_recording.mjs").string(), file.string()}, dir / "decoded.json"), 0)
      << slurp(dir / "decoded.json").substr(0, 4000);
}

// A file written by @mcap/core and @foxglove/rosmsg2-serialization (not by us) plays into a graph
// reader of each vendor: every message, its values, at the recorded 100 Hz; a channel of an unknown
// type is skipped with a warning and a cut message is not published.
TEST(PlayRecording, FileWrittenByTheEcosystemPlaysWithItsTiming) {
  const fs::path dir = freshDir("play_foreign");
  const fs::path file = dir / "foreign.mcap";
  ASSERT_EQ(node({(kNodeTools / "write_recording.mjs").string(), file.string()}, dir / "write.log"), 0)
      << slurp(dir / "write.log");
  const int domain = test::testDomain(82);
  struct Arrival {
    std::chrono::steady_clock::time_point at;
    double x;
  };
  std::mutex mutex;
  std::map<std::string, std::vector<Arrival>> arrivals;
  std::vector<std::unique_ptr<runtime::Transport>> transports;
  std::vector<std::unique_ptr<runtime::RawReader>> readers;
  for (const auto vendor : {runtime::Vendor::FastDds, runtime::Vendor::CycloneDds}) {
    transports.push_back(test::transportFor(vendor, domain, "play_reader"));
    const std::string name = std::string(runtime::vendorName(vendor));
    readers.push_back(transports.back()->createReader(
        "rt/robot/cmd_twist", runtime::messageType<geometry_msgs::msg::dds_::TwistStamped_>(), runtime::qos::stream(),
        [&, name](void* sample, const runtime::SampleMeta&) {
          const auto* t = static_cast<const geometry_msgs::msg::dds_::TwistStamped_*>(sample);
          std::lock_guard l(mutex);
          arrivals[name].push_back({std::chrono::steady_clock::now(), t->twist().linear().x()});
        }));
  }
  ASSERT_EQ(runLogged(kExe, {"play", file.string(), "--domain", std::to_string(domain), "--delay", "2", "--quiet"},
                      dir / "play.log"),
            0)
      << slurp(dir / "play.log");
  const std::string log = slurp(dir / "play.log");
  EXPECT_NE(log.find("published 220 messages"), std::string::npos) << log;
  // The unknown type is skipped with a warning, the cut message is refused, the rest plays.
  EXPECT_NE(log.find("skipping /acme/gadget: schema 'acme_msgs/msg/Gadget' is not a type of this project"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("1 messages did not decode as their type and were not published"), std::string::npos) << log;
  std::this_thread::sleep_for(300ms);
  std::lock_guard l(mutex);
  for (const auto& [name, list] : arrivals) {
    ASSERT_EQ(list.size(), 200u) << name;
    for (std::size_t i = 0; i < list.size(); ++i) ASSERT_DOUBLE_EQ(list[i].x, static_cast<double>(i) * 1e-3) << name;
    const double span = std::chrono::duration<double>(list.back().at - list.front().at).count();
    EXPECT_NEAR(span, 1.99, 0.15) << name;  // 199 periods of 10 ms
  }
  EXPECT_EQ(arrivals.size(), 2u);
}

// --loop starts again at the end until Ctrl-C; --rate 4 plays the 2 s file in 0.5 s per pass.
TEST(PlayRecording, LoopRepeatsUntilInterrupted) {
  const fs::path dir = freshDir("play_loop");
  const fs::path file = dir / "foreign.mcap";
  ASSERT_EQ(node({(kNodeTools / "write_recording.mjs").string(), file.string()}, dir / "write.log"), 0);
  const int domain = test::testDomain(82);
  std::atomic<int> twists{0};
  auto transport = test::transportFor(runtime::Vendor::CycloneDds, domain, "loop_reader");
  auto reader =
      transport->createReader("rt/robot/cmd_twist", runtime::messageType<geometry_msgs::msg::dds_::TwistStamped_>(),
                              runtime::qos::stream(), [&](void*, const runtime::SampleMeta&) { ++twists; });
  {
    Background player(
        {"play", file.string(), "--domain", std::to_string(domain), "--loop", "--rate", "4", "--delay", "1", "--quiet"},
        dir / "play.log");
    std::this_thread::sleep_for(4s);  // 1 s delay, then about six passes
  }                                   // SIGINT
  EXPECT_GE(twists.load(), 3 * 200) << slurp(dir / "play.log");
  EXPECT_NE(slurp(dir / "play.log").find("loops"), std::string::npos) << slurp(dir / "play.log");
}

// Images recorded from one graph, replayed into a graph that has no simulator: its segmentation
// segments them (probe/geometry replayed latched, as recorded), its estimation and servo compute
// the features against the target its mission sends.
TEST(PlayRecording, ReplayedImagesDriveSegmentation) {
  const fs::path dir = freshDir("replay_images");
  const std::string domain = std::to_string(test::testDomain(80));
  const fs::path file = dir / "images.mcap";
  {
    const std::string scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_long_running.yaml";
    Background graph({"launch", std::string(SONOSERVO_BRINGUP_DIR) + "/sim_mixed.launch.yaml", "--scenario", scenario,
                      "--domain", domain, "--out", (dir / "graph").string(), "--no-plots"},
                     dir / "graph.log");
    ASSERT_EQ(runLogged(kExe,
                        {"record", "--topics", "/probe/image", "/probe/geometry", "/probe/pose", "--domain", domain,
                         "--duration", "5", "-o", file.string(), "--quiet"},
                        dir / "record.log"),
              0)
        << slurp(dir / "record.log");
  }
  const auto own = readOwn(file);
  const std::size_t images = own.logTimes.at("/probe/image").size();
  ASSERT_GT(images, 50u);
  EXPECT_EQ(own.logTimes.size(), 3u);  // only the topics asked for
  std::atomic<int> contours{0}, features{0};
  auto transport = test::transportFor(runtime::Vendor::FastDds, std::stoi(domain), "replay_observer");
  auto reader =
      transport->createReader("rt/segmentation/contour", runtime::messageType<sonoservo_msgs::msg::dds_::Contour_>(),
                              runtime::qos::stream(), [&](void* sample, const runtime::SampleMeta&) {
                                if (!static_cast<sonoservo_msgs::msg::dds_::Contour_*>(sample)->points().empty())
                                  ++contours;
                              });
  auto featureReader =
      transport->createReader("rt/servo/features", runtime::messageType<sonoservo_msgs::msg::dds_::ServoFeatures_>(),
                              runtime::qos::stream(), [&](void* sample, const runtime::SampleMeta&) {
                                if (static_cast<sonoservo_msgs::msg::dds_::ServoFeatures_*>(sample)->s().size() == 5)
                                  ++features;
                              });
  Background perception({"launch", (fs::path(SONOSERVO_RECORDING_TEST_DIR) / "replay_perception.launch.yaml").string(),
                         "--domain", domain, "--out", (dir / "perception").string(), "--no-plots"},
                        dir / "perception.log");
  ASSERT_EQ(runLogged(kExe, {"play", file.string(), "--domain", domain, "--delay", "3", "--restamp", "--quiet"},
                      dir / "play.log"),
            0)
      << slurp(dir / "play.log");
  std::this_thread::sleep_for(500ms);
  // Every replayed image after the geometry is segmented (a few before it are refused, and say so),
  // and the estimation and the servo run on them (features against the mission's target).
  EXPECT_GT(contours.load(), static_cast<int>(images * 8 / 10)) << slurp(dir / "perception.log");
  EXPECT_GT(features.load(), static_cast<int>(images * 7 / 10)) << slurp(dir / "perception.log");
}

// The offline mode on a recording of the graph: the same segmentation and features as the graph's
// own servo computed on those frames (read back from the recorded /servo/features), s* from the
// recorded target, model-free normals from the recorded poses, trace.csv and the figures.
TEST(PlayRecording, OfflineModeReproducesTheGraphsFeatures) {
  const fs::path dir = freshDir("offline");
  const std::string domain = std::to_string(test::testDomain(80));
  const fs::path file = dir / "run.mcap";
  const std::string scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_long_running.yaml";
  {
    Background graph({"launch", std::string(SONOSERVO_BRINGUP_DIR) + "/sim_mixed.launch.yaml", "--scenario", scenario,
                      "--domain", domain, "--out", (dir / "graph").string(), "--no-plots"},
                     dir / "graph.log");
    ASSERT_EQ(
        runLogged(kExe, {"record", "--all", "--domain", domain, "--duration", "6", "-o", file.string(), "--quiet"},
                  dir / "record.log"),
        0)
        << slurp(dir / "record.log");
  }
  // The same scenario, with the curved-line estimator instead of the model's normals.
  std::string yaml = slurp(scenario);
  yaml.replace(yaml.find("normals: model"), 14, "normals: curved_line");
  yaml += "\nexcitation: {velocity: [0, 0, 0.002, 0.02, 0, 0], iterations: 10}\n";  // validated, unused offline
  std::ofstream(dir / "offline.yaml") << yaml;
  const fs::path out = dir / "offline";
  ASSERT_EQ(runLogged(kExe,
                      {"play", file.string(), "--offline", "--scenario", (dir / "offline.yaml").string(), "--out",
                       out.string()},
                      dir / "offline.log"),
            0)
      << slurp(dir / "offline.log");
  const std::string log = slurp(dir / "offline.log");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m,
                                std::regex("offline: ([0-9]+) images, ([0-9]+) segmented, ([0-9]+) with normals, "
                                           "([0-9]+) with s\\*.*time 0 = stamp ([0-9]+) ns")))
      << log;
  const int images = std::stoi(m[1]), segmented = std::stoi(m[2]), withNormals = std::stoi(m[3]);
  const int withTarget = std::stoi(m[4]);
  const std::int64_t t0 = std::stoll(m[5]);
  EXPECT_GT(images, 100);
  EXPECT_GE(segmented, images - 3) << log;       // all but images that came before the geometry
  EXPECT_EQ(withTarget, segmented);              // the latched target was recorded first
  EXPECT_GT(withNormals, segmented / 2) << log;  // after the estimator's start-up
  for (const char* figure : {"feature_errors.png", "velocities.png", "trajectory.png", "contours.png"})
    EXPECT_TRUE(fs::exists(out / figure)) << figure;

  // The graph's own features of the same frames, by stamp.
  std::map<std::int64_t, std::vector<double>> graphFeatures;
  mcap::ReadHandler h;
  const auto& type = runtime::messageType<sonoservo_msgs::msg::dds_::ServoFeatures_>();
  auto typed = type.createTypeSupport();
  sonoservo_msgs::msg::dds_::ServoFeatures_ f;
  h.onMessage = [&](const mcap::MessageView& v, const mcap::Channel& c) {
    if (c.topic != "/servo/features") return true;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(v.data.size()));
    std::memcpy(payload.data, v.data.data(), v.data.size());
    payload.length = static_cast<std::uint32_t>(v.data.size());
    if (typed->deserialize(&payload, &f))
      graphFeatures[static_cast<std::int64_t>(f.header().stamp().sec()) * 1'000'000'000 +
                    f.header().stamp().nanosec()] = f.s();
    return true;
  };
  ASSERT_FALSE(mcap::readMcap(file.string(), h).error);
  std::ifstream trace(out / "trace.csv");
  std::string line;
  std::getline(trace, line);
  ASSERT_EQ(line.rfind("time,target,phase,iteration,s_xg,s_yg,s_alpha,s_sqrt_a,s_l1,s_star_xg", 0), 0u) << line;
  int rows = 0, compared = 0;
  while (std::getline(trace, line)) {
    ++rows;
    std::stringstream cells(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    const auto stamp = t0 + static_cast<std::int64_t>(std::llround(std::stod(c[0]) * 1e9));
    const auto near = graphFeatures.lower_bound(stamp - 1'000'000);  // time is printed to 6 digits
    if (near == graphFeatures.end() || near->first > stamp + 1'000'000) continue;
    ++compared;
    for (int k = 0; k < 5; ++k)
      ASSERT_NEAR(std::stod(c[4 + k]), near->second[k], 1e-5 * std::max(1.0, std::abs(near->second[k])))
          << "feature " << k << " of the frame at " << c[0] << " s";
  }
  EXPECT_EQ(rows, segmented);
  EXPECT_GT(compared, segmented * 8 / 10);  // frames the recording also has the servo's features of
}

// A damaged recording plays up to the damage, then says where it is and fails.
TEST(PlayRecording, DamagedFilePlaysItsIntactPartAndNamesTheOffset) {
  const fs::path dir = freshDir("play_damaged");
  const fs::path file = dir / "foreign.mcap";
  ASSERT_EQ(node({(kNodeTools / "write_recording.mjs").string(), file.string()}, dir / "write.log"), 0);
  std::vector<char> bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes.resize(bytes.size() / 2);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  const int status = runLogged(
      kExe, {"play", file.string(), "--domain", std::to_string(test::testDomain(82)), "--delay", "0", "--rate", "10"},
      dir / "play.log");
  const std::string log = slurp(dir / "play.log");
  EXPECT_EQ(status, 1) << log;
  EXPECT_NE(log.find("MCAP damaged at byte"), std::string::npos) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("published ([0-9]+) messages"))) << log;
  EXPECT_GT(std::stoi(m[1]), 50);  // the intact chunks before the cut
  EXPECT_LT(std::stoi(m[1]), 220);
}

}  // namespace
}  // namespace sonoservo
