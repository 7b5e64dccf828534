// End to end through the `sonoservo` executable, as a user runs it: the launch files reach the
// scenario's targets in one process, one process per container, Fast DDS only, Cyclone only and
// mixed, and agree with `sonoservo sim` on the same scenario. An independent reader (this test's
// own participant) counts rt/robot/cmd_twist and rt/probe/image, and sees the robot stop within
// 100 ms when the control process is SIGKILLed.
#include "../dds/typed_probe.hpp"
#include "graph_process_support.hpp"
#include "graph_test_support.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <regex>

#include <sonoservo/runtime/topic_tools.hpp>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::graph_test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kExe = SONOSERVO_EXECUTABLE;
const std::string kBringup = SONOSERVO_BRINGUP_DIR;
const std::string kScenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_fast.yaml";

// Bounds between the graph (real time, binary images + segmentation, a 500 Hz robot with
// acceleration limits) and the simulated loop (exact sections, the twist applied for exactly one
// period) on the same scenario; measured differences are in components/launch/README.md.
constexpr double kIterationSlack = 0.25;  // relative, plus kIterationFloor frames
constexpr int kIterationFloor = 8;
constexpr double kPositionAgreement = 2e-3;  // m between the two reached poses
constexpr double kRotationAgreement = 0.05;  // rad

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sonoservo_graph_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Runs the executable; returns its exit status, its output in `log`.
int run(const std::vector<std::string>& args, const fs::path& log) { return runLogged(kExe, args, log); }

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(std::ifstream(dir / "summary.json")); }

/// sim_mixed.launch.yaml with every container on one vendor.
fs::path singleVendorLaunch(const fs::path& dir, const std::string& vendor) {
  std::string text = slurp(kBringup + "/sim_mixed.launch.yaml");
  text = std::regex_replace(text, std::regex("vendor: (fastdds|cyclonedds)"), "vendor: " + vendor);
  text = std::regex_replace(text, std::regex("scenario: scenarios/"), "scenario: " + kBringup + "/scenarios/");
  const fs::path file = dir / (vendor + ".launch.yaml");
  std::ofstream(file) << text;
  return file;
}

/// `sonoservo sim` on the same scenario, run once per scenario.
const nlohmann::json& simReference(const std::string& scenario = kScenario) {
  static std::map<std::string, nlohmann::json> references;
  if (auto found = references.find(scenario); found != references.end()) return found->second;
  const fs::path dir = tempDir("sim_reference_" + std::to_string(references.size()));
  EXPECT_EQ(run({"sim", "--scenario", scenario, "--out", dir.string(), "--no-plots"}, dir / "log.txt"), 0)
      << slurp(dir / "log.txt");
  return references[scenario] = summary(dir);
}

void expectReachedAndAgreesWithSim(const fs::path& dir, int status) {
  ASSERT_EQ(status, 0) << slurp(dir / "log.txt");
  const auto s = summary(dir);
  ASSERT_TRUE(s["ok"].get<bool>()) << s.dump(2);
  ASSERT_EQ(s["targets"].size(), 1u);
  const auto& graph = s["targets"][0];
  const auto& sim = simReference()["targets"][0];
  EXPECT_TRUE(graph["converged"].get<bool>());
  EXPECT_LT(graph["feature_error_norm"].get<double>(), 1e-3);
  const int gi = graph["iterations"].get<int>(), si = sim["iterations"].get<int>();
  EXPECT_LE(std::abs(gi - si), kIterationFloor + kIterationSlack * si) << "graph " << gi << " vs sim " << si;
  std::array<double, 6> a{}, b{};
  for (int k = 0; k < 6; ++k) {
    a[k] = graph["reached_pose"][k].get<double>();
    b[k] = sim["reached_pose"][k].get<double>();
  }
  const sonoservo::Pose pa = sonoservo::Pose::fromVector(a), pb = sonoservo::Pose::fromVector(b);
  EXPECT_LT(positionDistance(pa, pb), kPositionAgreement);
  EXPECT_LT(rotationDistance(pa, pb), kRotationAgreement);
  std::cerr << "graph vs sim: iterations " << gi << " / " << si << ", reached poses " << positionDistance(pa, pb) * 1e3
            << " mm / " << rotationDistance(pa, pb) << " rad apart\n";
  EXPECT_TRUE(fs::exists(dir / "trace.csv"));
  EXPECT_GT(slurp(dir / "trace.csv").size(), 1000u);
}

TEST(GraphEndToEnd, SingleProcess) {
  const fs::path dir = tempDir("single");
  expectReachedAndAgreesWithSim(
      dir, run({"launch", kBringup + "/sim.launch.yaml", "--scenario", kScenario, "--domain",
                std::to_string(graphDomain(8)), "--out", dir.string(), "--single-process", "--no-plots"},
               dir / "log.txt"));
}

TEST(GraphEndToEnd, ProcessPerContainerMixedVendors) {
  const fs::path dir = tempDir("mixed");
  expectReachedAndAgreesWithSim(dir,
                                run({"launch", kBringup + "/sim_mixed.launch.yaml", "--scenario", kScenario, "--domain",
                                     std::to_string(graphDomain(9)), "--out", dir.string(), "--no-plots"},
                                    dir / "log.txt"));
}

TEST(GraphEndToEnd, FastDdsOnly) {
  const fs::path dir = tempDir("fast");
  expectReachedAndAgreesWithSim(
      dir, run({"launch", singleVendorLaunch(dir, "fastdds").string(), "--scenario", kScenario, "--domain",
                std::to_string(graphDomain(10)), "--out", dir.string(), "--no-plots"},
               dir / "log.txt"));
}

TEST(GraphEndToEnd, CycloneDdsOnly) {
  const fs::path dir = tempDir("cyclone");
  expectReachedAndAgreesWithSim(
      dir, run({"launch", singleVendorLaunch(dir, "cyclonedds").string(), "--scenario", kScenario, "--domain",
                std::to_string(graphDomain(11)), "--out", dir.string(), "--no-plots"},
               dir / "log.txt"));
}

// Model-free (curved-line normals, METHOD 8) through the mixed graph, to the scenario's own
// tolerance of 1e-6: needs the ramped edges of the graph's binary probe (hard one-pixel edges
// floor at |s - s*| ~ 1.4e-5). Three features leave the pose under-determined, so the reached
// poses of graph and sim are not compared, only the error and the number of frames.
TEST(GraphEndToEnd, ModelFreeReachesTheScenarioToleranceThroughTheMixedGraph) {
  const fs::path dir = tempDir("model_free");
  const std::string scenario = kBringup + "/scenarios/ellipsoid_curved_line.yaml";
  ASSERT_EQ(run({"launch", kBringup + "/sim_mixed.launch.yaml", "--scenario", scenario, "--domain",
                 std::to_string(graphDomain(16)), "--out", dir.string(), "--no-plots"},
                dir / "log.txt"),
            0)
      << slurp(dir / "log.txt");
  const auto s = summary(dir);
  ASSERT_TRUE(s["ok"].get<bool>()) << s.dump(2);
  const auto& graph = s["targets"][0];
  const auto& sim = simReference(scenario)["targets"][0];
  EXPECT_TRUE(graph["converged"].get<bool>());
  EXPECT_LE(graph["feature_error_norm"].get<double>(), 1e-6);
  const int gi = graph["iterations"].get<int>(), si = sim["iterations"].get<int>();
  EXPECT_LE(std::abs(gi - si), kIterationFloor + kIterationSlack * si) << "graph " << gi << " vs sim " << si;
}

TEST(GraphEndToEnd, BadLaunchFileIsAUsageError) {
  const fs::path dir = tempDir("bad");
  std::ofstream(dir / "bad.launch.yaml")
      << "scenario: " << kScenario << "\ncontainers:\n  - {name: c, vendor: opendds, components: [{type: servo}]}\n";
  EXPECT_EQ(run({"launch", (dir / "bad.launch.yaml").string(), "--out", dir.string()}, dir / "log.txt"), 2);
  EXPECT_NE(slurp(dir / "log.txt").find("containers[0].vendor: unknown vendor 'opendds'"), std::string::npos)
      << slurp(dir / "log.txt");
}

/// Output of `sonoservo ARGS` (stdout and stderr).
std::string output(const std::vector<std::string>& args, const fs::path& dir, const std::string& name) {
  run(args, dir / name);
  return slurp(dir / name);
}

TEST(GraphEndToEnd, TopicToolsSeeARunningGraph) {
  const fs::path dir = tempDir("topic");
  const std::string domain = std::to_string(graphDomain(13));
  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    const std::string log = (dir / "log.txt").string();
    freopen(log.c_str(), "w", stdout);
    freopen(log.c_str(), "a", stderr);
    // A scenario of minutes (gain 0.07) keeps the graph running during the checks, however slow
    // they are on a loaded machine (the default scenario ends after ~19 s, which they can outlast).
    const std::string scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_long_running.yaml";
    execl(kExe.c_str(), kExe.c_str(), "launch", (kBringup + "/sim_mixed.launch.yaml").c_str(), "--scenario",
          scenario.c_str(), "--domain", domain.c_str(), "--out", dir.c_str(), "--no-plots", nullptr);
    _exit(127);
  }
  const std::string list = output({"topic", "list", "--domain", domain, "--time", "4"}, dir, "list.txt");
  const std::string hz = output({"topic", "hz", "robot/cmd_twist", "--domain", domain, "--vendor", "cyclonedds",
                                 "--count", "1", "--window", "3", "--discovery", "4"},
                                dir, "hz.txt");
  const std::string echo = output(
      {"topic", "echo", "servo/features", "--domain", domain, "--count", "1", "--duration", "5"}, dir, "echo.txt");
  kill(launcher, SIGINT);  // Ctrl-C: the launcher stops the graph cleanly and writes its results
  int raw = 0;
  const bool ended = test::waitFor([&] { return waitpid(launcher, &raw, WNOHANG) == launcher; }, 20s);
  if (!ended) {
    kill(launcher, SIGKILL);
    waitpid(launcher, &raw, 0);
  }
  for (const char* topic : {"rt/probe/image", "rt/robot/cmd_twist", "rt/estimation/normals", "rt/servo/status"})
    EXPECT_NE(list.find(topic), std::string::npos) << topic << "\n" << list;
  EXPECT_NE(list.find("[geometry_msgs::msg::dds_::TwistStamped_]"), std::string::npos) << list;
  const std::smatch rate = [&] {
    std::smatch m;
    std::regex_search(hz, m, std::regex("rt/robot/cmd_twist: ([0-9.]+) Hz"));
    return m;
  }();
  ASSERT_FALSE(rate.empty()) << hz;
  // 3 s window (1500 samples); measured 499.96-500.04 Hz: 3 % leaves room for a loaded machine.
  EXPECT_NEAR(std::stod(rate[1]), 500.0, 15.0) << hz;
  EXPECT_NE(echo.find("interaction_matrix:"), std::string::npos) << echo;
  EXPECT_NE(echo.find("alpha"), std::string::npos) << echo;
  EXPECT_TRUE(ended) << slurp(dir / "log.txt");
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 1) << slurp(dir / "log.txt");  // interrupted: not reached
  EXPECT_NE(slurp(dir / "log.txt").find("stopping: interrupted"), std::string::npos) << slurp(dir / "log.txt");
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

TEST(GraphEndToEnd, RatesAndSigkillOfTheControlProcessStopsTheRobot) {
  const fs::path dir = tempDir("kill");
  const int domain = graphDomain(12);
  // An independent reader on its own participant (Fast DDS; the graph is mixed).
  auto reader = test::transportFor(runtime::Vendor::FastDds, domain, "independent_reader");
  std::mutex mutex;
  std::vector<Clock::time_point> commands, images;
  struct PoseArrival {
    Clock::time_point at;
    Eigen::Vector3d position;
  };
  std::vector<PoseArrival> poses;
  auto commandReader =
      reader->createReader("rt/robot/cmd_twist", runtime::messageType<geometry_msgs::msg::dds_::TwistStamped_>(),
                           runtime::observerQos(), [&](void*, const runtime::SampleMeta&) {
                             std::lock_guard l(mutex);
                             commands.push_back(Clock::now());
                           });
  auto imageReader = reader->createReader("rt/probe/image", runtime::messageType<sensor_msgs::msg::dds_::Image_>(),
                                          runtime::observerQos(), [&](void*, const runtime::SampleMeta&) {
                                            std::lock_guard l(mutex);
                                            images.push_back(Clock::now());
                                          });
  auto poseReader = reader->createReader(
      "rt/robot/probe_pose", runtime::messageType<geometry_msgs::msg::dds_::PoseStamped_>(), runtime::observerQos(),
      [&](void* sample, const runtime::SampleMeta&) {
        const auto& p = static_cast<const geometry_msgs::msg::dds_::PoseStamped_*>(sample)->pose().position();
        std::lock_guard l(mutex);
        poses.push_back({Clock::now(), Eigen::Vector3d(p.x(), p.y(), p.z())});
      });

  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    const std::string log = (dir / "log.txt").string();
    freopen(log.c_str(), "w", stdout);
    freopen(log.c_str(), "a", stderr);
    // Two targets: about 6 s of motion, enough for a 2 s rate window and a kill while moving.
    const std::string twoTargets = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_fast_two_targets.yaml";
    execl(kExe.c_str(), kExe.c_str(), "launch", (kBringup + "/sim_mixed.launch.yaml").c_str(), "--scenario",
          twoTargets.c_str(), "--domain", std::to_string(domain).c_str(), "--out", dir.c_str(), "--no-plots", nullptr);
    _exit(127);
  }
  auto moving = [&](Clock::time_point since) {
    std::lock_guard l(mutex);
    for (std::size_t i = 1; i < poses.size(); ++i)
      if (poses[i].at > since && (poses[i].position - poses[i - 1].position).norm() > 1e-9) return true;
    return false;
  };
  // Wait until the probe moves (the graph is up and servoing), then measure the rates for 2 s.
  const bool started = test::waitFor([&] { return moving(Clock::now() - 50ms); }, 30s);
  if (!started) {
    kill(launcher, SIGINT);
    waitpid(launcher, nullptr, 0);
    FAIL() << "the probe never moved\n" << slurp(dir / "log.txt");
  }
  const auto windowStart = Clock::now();
  std::this_thread::sleep_for(2s);
  const auto windowEnd = Clock::now();
  auto within = [&](const std::vector<Clock::time_point>& all) {
    std::lock_guard l(mutex);
    std::vector<Clock::time_point> out;
    for (auto t : all)
      if (t >= windowStart && t < windowEnd) out.push_back(t);
    return out;
  };
  const auto commandRate = runtime::rateOf(within(commands));
  const auto imageRate = runtime::rateOf(within(images));
  std::cerr << "independent reader: rt/robot/cmd_twist " << commandRate.rateHz << " Hz (max gap "
            << commandRate.maxPeriod * 1e3 << " ms), rt/probe/image " << imageRate.rateHz << " Hz\n";
  // Measured 499.96-500.04 Hz and 24.99-25.00 Hz (docs/graph.md "Rates and stop"); 3 % / 4 % of margin
  // for a loaded 2-core machine (the test holds the realtime_graph lock: no other graph runs).
  EXPECT_NEAR(commandRate.rateHz, 500.0, 15.0);
  EXPECT_NEAR(imageRate.rateHz, 25.0, 1.0);

  // SIGKILL the control container while the probe is moving.
  const pid_t control = containerPid(launcher, "control");
  ASSERT_GT(control, 0) << "no child of the launcher names container 'control'";
  ASSERT_TRUE(moving(Clock::now() - 30ms)) << "the probe was not moving before the kill";
  const auto killedAt = Clock::now();
  ASSERT_EQ(kill(control, SIGKILL), 0);
  std::this_thread::sleep_for(600ms);
  Clock::time_point lastMove = killedAt, lastArrival = killedAt;
  std::size_t after = 0;
  {
    std::lock_guard l(mutex);
    for (std::size_t i = 1; i < poses.size(); ++i) {
      if (poses[i].at <= killedAt) continue;
      ++after;
      lastArrival = poses[i].at;
      if ((poses[i].position - poses[i - 1].position).norm() > 1e-9) lastMove = poses[i].at;
    }
  }
  const double stopMs = std::chrono::duration<double, std::milli>(lastMove - killedAt).count();
  std::cerr << "probe pose stopped moving " << stopMs << " ms after SIGKILL of the control process (" << after
            << " pose samples after the kill)\n";
  // The robot kept publishing: the pose was seen standing still, not merely no longer sent.
  const double stillMs = std::chrono::duration<double, std::milli>(lastArrival - lastMove).count();
  EXPECT_GT(stillMs, 50.0);
  // Measured 20.5-21.8 ms (the robot's 20 ms command watchdog): about 2x of margin.
  EXPECT_LT(stopMs, 40.0);

  // The launcher notices the dead container, stops the rest and reports the target not reached.
  int raw = 0;
  const bool ended = test::waitFor([&] { return waitpid(launcher, &raw, WNOHANG) == launcher; }, 20s);
  if (!ended) {
    kill(launcher, SIGKILL);
    waitpid(launcher, &raw, 0);
  }
  EXPECT_TRUE(ended) << slurp(dir / "log.txt");
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 1) << slurp(dir / "log.txt");
  EXPECT_NE(slurp(dir / "log.txt").find("container 'control' exited"), std::string::npos) << slurp(dir / "log.txt");
  EXPECT_EQ(containerPid(launcher, "perception"), -1);  // every child reaped
}

}  // namespace
}  // namespace sonoservo::graph_test
