// Fault injection through the `sonoservo` executable (issue #11): a graph that loses 30 % of its
// images and gets its poses late and jittered still converges; a stalled segmentation makes the
// servo say "no frames" and the robot rest, then resumes; killing the perception or the robot
// container stops the robot (within 100 ms for perception) and the launcher reports which
// container died and reaps the others; a respawned perception container lets the servo finish its target.
// (Killing the control container is in test_graph_e2e.)
#include "graph_process_support.hpp"
#include "graph_test_support.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

namespace sonoservo::graph_test {
namespace {

using namespace std::chrono_literals;

const std::string kExe = SONOSERVO_EXECUTABLE;
const std::string kBringup = SONOSERVO_BRINGUP_DIR;
const std::string kScenarios = SONOSERVO_TEST_SCENARIO_DIR;

/// sim_mixed.launch.yaml on `scenario`, with `extra` YAML inserted after the named component's
/// parameters (e.g. `faults: {...}`) and `containerExtra` after a container's vendor line.
struct LaunchEdit {
  std::string component, componentYaml;
  std::string container, containerYaml;
};

fs::path writeLaunch(const fs::path& dir, const std::string& scenario, const std::vector<LaunchEdit>& edits) {
  std::string text = slurp(kBringup + "/sim_mixed.launch.yaml");
  text = std::regex_replace(text, std::regex("scenario: scenarios/[a-z0-9_]+\\.yaml"), "scenario: " + scenario);
  for (const auto& e : edits) {
    if (!e.component.empty()) {
      const std::string anchor = "name: " + e.component + ",";
      const auto at = text.find(anchor);
      if (at == std::string::npos) throw std::runtime_error("no component " + e.component);
      const auto end = text.find("}}", at);  // the parameters map closes the entry
      text.insert(end + 1, ", " + e.componentYaml);
    }
    if (!e.container.empty()) {
      const std::string anchor = "- name: " + e.container + "\n    vendor: ";
      const auto at = text.find(anchor);
      if (at == std::string::npos) throw std::runtime_error("no container " + e.container);
      const auto end = text.find('\n', at + anchor.size());
      text.insert(end + 1, "    " + e.containerYaml + "\n");
    }
  }
  const fs::path file = dir / "faults.launch.yaml";
  std::ofstream(file) << text;
  return file;
}

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(std::ifstream(dir / "summary.json")); }

void expectConverged(const fs::path& dir, int status, const std::string& log) {
  ASSERT_EQ(status, 0) << log;
  const auto s = summary(dir);
  ASSERT_TRUE(s["ok"].get<bool>()) << s.dump(2);
  EXPECT_TRUE(s["targets"][0]["converged"].get<bool>());
}

/// Waits until the probe moves (the graph is up and servoing), lets it move 0.5 s more, then
/// SIGKILLs the named container; returns the time of the kill.
Clock::time_point killWhileMoving(const GraphObserver& observer, const LaunchedGraph& graph, const std::string& name) {
  if (!test::waitFor([&] { return observer.movedAfter(Clock::now() - 50ms); }, 40s))
    throw std::runtime_error("the probe never moved\n" + graph.log());
  std::this_thread::sleep_for(500ms);
  const pid_t pid = containerPid(graph.pid(), name);
  if (pid <= 0) throw std::runtime_error("no container '" + name + "' under the launcher");
  if (!observer.movedAfter(Clock::now() - 30ms)) throw std::runtime_error("the probe was not moving before the kill");
  const auto killedAt = Clock::now();
  if (kill(pid, SIGKILL) != 0) throw std::runtime_error("kill failed");
  return killedAt;
}

TEST(GraphFaults, ImageLossAndLateJitteredPosesStillConverge) {
  const fs::path dir = freshDir("faults_loss");
  const int domain = graphDomain(20);
  const auto file = writeLaunch(
      dir, kScenarios + "/ellipsoid_fast.yaml",
      {{"segmentation", "faults: {seed: 3, inputs: [{topic: probe/image, drop: 0.3}]}", "", ""},
       {"estimation", "faults: {seed: 4, inputs: [{topic: probe/pose, delay: 0.03, jitter: 0.02}]}", "", ""},
       {"imaging", "faults: {seed: 5, inputs: [{topic: robot/probe_pose, delay: 0.03, jitter: 0.02}]}", "", ""}});
  LaunchedGraph graph(kExe, file, domain, dir);
  const int status = graph.wait(120s);
  const std::string log = graph.log();
  EXPECT_NE(log.find("runs with injected faults"), std::string::npos) << log;
  expectConverged(dir, status, log);
  // 30 % fewer frames reach the servo: the target takes more wall time, not more servo iterations.
  const auto s = summary(dir);
  std::cerr << "with 30 % image loss and 30 +- 20 ms pose delays: " << s["targets"][0]["iterations"]
            << " iterations, |s - s*| " << s["targets"][0]["feature_error_norm"] << "\n";
  EXPECT_LT(s["targets"][0]["feature_error_norm"].get<double>(), 1e-3);
}

TEST(GraphFaults, SegmentationStallFaultsTheServoRestsTheRobotThenResumes) {
  const fs::path dir = freshDir("faults_stall");
  const int domain = graphDomain(21);
  GraphObserver observer(domain);
  const auto file = writeLaunch(dir, kScenarios + "/ellipsoid_slow.yaml",
                                {{"segmentation", "faults: {stalls: [{at: 6.0, duration: 1.5}]}", "", ""}});
  LaunchedGraph graph(kExe, file, domain, dir);
  // Frames come back and the servo reaches its target.
  const int status = graph.wait(120s);
  expectConverged(dir, status, graph.log());
  EXPECT_NE(graph.log().find("injected stall"), std::string::npos);
  // The stall is the longest "no frames" episode (a loaded machine may add short ones): a FAULT,
  // never an abandonment, lasting about the stall (1.5 s less the 0.2 s frame_timeout).
  const auto episodes = observer.episodesWith("no frames");
  ASSERT_FALSE(episodes.empty()) << observer.statusLog() << graph.log();
  auto stall = episodes.front();
  for (const auto& e : episodes)
    if (e.second - e.first > stall.second - stall.first) stall = e;
  ASSERT_NE(stall.second, Clock::time_point::max()) << "the fault never ended\n" << observer.statusLog();
  const double seconds = std::chrono::duration<double>(stall.second - stall.first).count();
  std::cerr << "no-frames fault for " << seconds << " s during the 1.5 s stall\n";
  EXPECT_GT(seconds, 1.0);
  EXPECT_LT(seconds, 1.6);
  EXPECT_FALSE(observer.firstStatusWith("abandoned")) << observer.statusLog();
  // The robot is at rest while the servo reports the fault (the streamer's 0.1 s timeout and the
  // servo's zero command both stop it before the 0.2 s frame_timeout has passed).
  EXPECT_GT(observer.posesAfter(stall.first), 500u) << "the robot kept publishing its pose";
  EXPECT_EQ(observer.lastMoveAfter(stall.first, stall.second - 20ms), stall.first)
      << "the probe moved during the stall";
}

class GraphKill : public ::testing::TestWithParam<std::string> {};

// SIGKILL one container while the probe moves; `respawn: false` (the default).
TEST_P(GraphKill, TheRobotRestsAndTheLauncherNamesTheDeadContainer) {
  const std::string victim = GetParam();
  const fs::path dir = freshDir("faults_kill_" + victim);
  const int domain = graphDomain(victim == "perception" ? 22 : 23);
  GraphObserver observer(domain);
  LaunchedGraph graph(kExe, writeLaunch(dir, kScenarios + "/ellipsoid_slow.yaml", {}), domain, dir);
  const auto killedAt = killWhileMoving(observer, graph, victim);
  std::this_thread::sleep_for(600ms);
  if (victim == "perception") {
    // The robot kept publishing after its last move: it was seen at rest, not merely no longer sent.
    const auto lastMove = observer.lastMoveAfter(killedAt);
    const double stopMs = std::chrono::duration<double, std::milli>(lastMove - killedAt).count();
    const double stillMs =
        std::chrono::duration<double, std::milli>(observer.lastPoseAfter(killedAt) - lastMove).count();
    std::cerr << "probe at rest " << stopMs << " ms after SIGKILL of perception, seen still for " << stillMs << " ms\n";
    EXPECT_LT(stopMs, 100.0);
    EXPECT_GT(stillMs, 50.0);
  }
  // The launcher notices the death at once and stops the rest, control first (the servo's own
  // "no frames" fault, the fallback across hosts, is in the stall and respawn tests).
  const int status = graph.wait(30s);
  EXPECT_EQ(status, 1) << graph.log();
  EXPECT_NE(graph.log().find("container '" + victim + "' exited"), std::string::npos) << graph.log();
  const auto s = summary(dir);
  EXPECT_FALSE(s["ok"].get<bool>());
  EXPECT_NE(s["targets"][0]["fault"].get<std::string>().find(victim), std::string::npos) << s.dump(2);
  EXPECT_EQ(processesMentioning((dir / "faults.launch.yaml").string()), 0) << "a container outlived the launcher";
}
INSTANTIATE_TEST_SUITE_P(Containers, GraphKill, ::testing::Values("perception", "robot"));

TEST(GraphFaults, ARespawnedPerceptionContainerLetsTheServoFinish) {
  const fs::path dir = freshDir("faults_respawn");
  const int domain = graphDomain(24);
  GraphObserver observer(domain);
  const auto file = writeLaunch(dir, kScenarios + "/ellipsoid_slow.yaml",
                                {{"", "", "perception", "respawn: true\n    respawn_delay: 0.2"}});
  LaunchedGraph graph(kExe, file, domain, dir);
  const auto killedAt = killWhileMoving(observer, graph, "perception");
  ASSERT_TRUE(test::waitFor([&] { return observer.firstStatusWith("no frames").has_value(); }, 5s))
      << observer.statusLog();
  // The new perception process images again and the probe moves again.
  ASSERT_TRUE(test::waitFor([&] { return observer.movedAfter(killedAt + 300ms); }, 20s)) << graph.log();
  const int status = graph.wait(120s);
  expectConverged(dir, status, graph.log());
  EXPECT_NE(graph.log().find("container 'perception' respawned (1 of 3)"), std::string::npos) << graph.log();
}

}  // namespace
}  // namespace sonoservo::graph_test
