// Launch files: the shipped ones parse; every kind of mistake is an error naming the key; the
// substitutions; child processes are always reaped.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>

#include "sonoservo/launch/child_process.hpp"
#include "sonoservo/launch/launch_file.hpp"
#include "sonoservo/launch/mission_recorder.hpp"

#ifndef SONOSERVO_BRINGUP_DIR
#error "SONOSERVO_BRINGUP_DIR must point to bringup/"
#endif

namespace sonoservo::launch {
namespace {

const std::vector<std::string> kTypes{"imaging", "segmentation",     "estimation",
                                      "servo",   "command_streamer", "sim_robot"};
const std::string kBringup = SONOSERVO_BRINGUP_DIR;

LaunchFile parse(const std::string& text, const LaunchOverrides& overrides = {}) {
  return parseLaunchFile(YAML::Load(text), kBringup + "/test.launch.yaml", overrides, kTypes);
}

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const LaunchError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kMinimal = R"(
scenario: scenarios/ellipsoid_model_l1.yaml
domain: 7
containers:
  - name: control
    vendor: cyclonedds
    components:
      - {type: servo, parameters: {scenario: $(scenario), max_frame_age: 0.5}}
      - {type: command_streamer, name: streamer, realtime: true, parameters: {rate: 500.0}}
)";

TEST(LaunchFile, ParsesAndSubstitutes) {
  const LaunchFile f = parse(kMinimal);
  EXPECT_EQ(f.domain, 7);
  ASSERT_EQ(f.containers.size(), 1u);
  const auto& c = f.container("control");
  EXPECT_EQ(c.vendor, "cyclonedds");
  ASSERT_EQ(c.components.size(), 2u);
  EXPECT_EQ(c.components[0].name, "servo");  // defaults to the type
  EXPECT_EQ(c.components[0].parameters["scenario"].as<std::string>(),
            std::filesystem::path(kBringup + "/scenarios/ellipsoid_model_l1.yaml").lexically_normal().string());
  EXPECT_DOUBLE_EQ(c.components[0].parameters["max_frame_age"].as<double>(), 0.5);
  EXPECT_TRUE(c.components[1].realtime);
  EXPECT_TRUE(c.has("command_streamer"));
  EXPECT_THROW(f.container("perception"), LaunchError);
}

TEST(LaunchFile, OverridesReplaceScenarioAndDomain) {
  const auto other = std::filesystem::path(kBringup) / "scenarios/ellipsoid_model_phi1.yaml";
  const LaunchFile f = parse(kMinimal, {other, 42});
  EXPECT_EQ(f.domain, 42);
  EXPECT_EQ(f.scenario, other.lexically_normal());
  EXPECT_EQ(f.containers[0].components[0].parameters["scenario"].as<std::string>(), other.lexically_normal().string());
}

TEST(LaunchFile, ErrorsNameTheProblem) {
  auto replaced = [](const std::string& from, const std::string& to) {
    std::string text = kMinimal;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  EXPECT_NE(errorOf(replaced("domain: 7", "domian: 7")).find("domian: unknown key"), std::string::npos);
  EXPECT_NE(
      errorOf(replaced("vendor: cyclonedds", "vendor: opendds")).find("containers[0].vendor: unknown vendor 'opendds'"),
      std::string::npos);
  EXPECT_NE(errorOf(replaced("type: servo", "type: servoo"))
                .find("containers[0].components[0].type: unknown component type 'servoo'"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced("realtime: true", "realtim: true")).find("realtim: unknown key"), std::string::npos);
  EXPECT_NE(errorOf(replaced("$(scenario)", "$(scenery)")).find("unknown substitution $(scenery)"), std::string::npos);
  EXPECT_NE(errorOf(replaced("domain: 7", "domain: 400")).find("domain: must be in [0, 232]"), std::string::npos);
  EXPECT_NE(errorOf(replaced("domain: 7", "domain: seven")).find("domain: expected an integer"), std::string::npos);
  EXPECT_NE(errorOf(replaced("realtime: true", "realtime: maybe")).find("realtime: expected true or false"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced("name: streamer", "name: servo")).find("component 'servo' is named twice"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced("ellipsoid_model_l1.yaml", "missing.yaml")).find("scenario: no file"), std::string::npos);
  // A name the OS refuses (ENAMETOOLONG) is an error too, not a filesystem_error (fuzz_launch_yaml).
  EXPECT_NE(errorOf(replaced("ellipsoid_model_l1.yaml", std::string(300, 'x'))).find("scenario: no file"),
            std::string::npos);
  EXPECT_NE(errorOf("scenario: scenarios/ellipsoid_model_l1.yaml\n").find("containers: missing"), std::string::npos);
  EXPECT_NE(errorOf("containers: []\n").find("scenario: missing"), std::string::npos);
  EXPECT_NE(errorOf("scenario: scenarios/ellipsoid_model_l1.yaml\ncontainers: []\n").find("non-empty list"),
            std::string::npos);
  EXPECT_NE(errorOf("- 1\n- 2\n").find("a launch file is a map"), std::string::npos);
  EXPECT_NE(
      errorOf(replaced("domain: 7", "mission: {capture: exactly}")).find("mission.capture: unknown value 'exactly'"),
      std::string::npos);
  EXPECT_NE(errorOf(replaced("domain: 7", "mission: {vendor: rti}")).find("mission.vendor: unknown vendor 'rti'"),
            std::string::npos);
  EXPECT_THROW(loadLaunchFile("/nonexistent.launch.yaml", {}, kTypes), LaunchError);
}

TEST(LaunchFile, ShippedLaunchFilesParse) {
  for (const char* name : {"sim.launch.yaml", "sim_mixed.launch.yaml"}) {
    const LaunchFile f = loadLaunchFile(kBringup + "/" + name, {}, kTypes);
    EXPECT_FALSE(f.containers.empty()) << name;
    for (const auto& c : f.containers)
      for (const auto& component : c.components)
        if (component.type != "command_streamer") {  // braces: EXPECT_* is an if/else (-Wdangling-else)
          EXPECT_TRUE(component.parameters["scenario"]) << name << " " << component.name;
        }
  }
  const LaunchFile mixed = loadLaunchFile(kBringup + "/sim_mixed.launch.yaml", {}, kTypes);
  ASSERT_EQ(mixed.containers.size(), 3u);
  EXPECT_EQ(mixed.container("perception").vendor, "fastdds");
  EXPECT_EQ(mixed.container("control").vendor, "cyclonedds");
  EXPECT_EQ(mixed.container("robot").vendor, "fastdds");
  EXPECT_TRUE(mixed.container("control").has("servo") && mixed.container("control").has("command_streamer"));
}

TEST(ChildProcess, StopsWithSigintAndAlwaysReaps) {
  auto child = ChildProcess::spawn({"/bin/sleep", "30"});
  EXPECT_TRUE(child.running());
  EXPECT_EQ(child.stop(std::chrono::seconds(5)), 128 + SIGINT);
  EXPECT_FALSE(child.running());
  EXPECT_THROW(ChildProcess::spawn({"/nonexistent/program"}), std::runtime_error);
  pid_t pid;
  {
    auto orphan = ChildProcess::spawn({"/bin/sleep", "30"});
    pid = orphan.pid();
  }  // destroyed while running: killed and reaped
  EXPECT_NE(::kill(pid, 0), 0);
}

using pipeline::ServoState;

config::Scenario twoTargets() {
  return config::loadScenarioFile(std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_fast_two_targets.yaml");
}

TEST(MissionRecorder, SendsTheNextTargetAfterConvergenceAndReportsLikeTheSim) {
  MissionRecorder m(twoTargets());
  ASSERT_EQ(m.targetCount(), 2);
  EXPECT_EQ(m.currentTarget(), 0);
  EXPECT_EQ(m.target(0).s_star.size(), 5);
  m.onPose({1.0, m.scenario().world.start_pose});
  m.onFeatures({1.0, 0, Eigen::VectorXd::Ones(5), m.target(0).s_star, Eigen::VectorXd::Constant(5, 1e-4),
                Eigen::MatrixXd::Identity(5, 6)});
  m.onCommand({1.0, Twist::Constant(0.01)});
  EXPECT_EQ(m.onStatus({ServoState::Servoing, 0, 0, 1.0, ""}), MissionAction::None);
  EXPECT_EQ(m.onStatus({ServoState::Fault, 0, 3, 1.0, "stale frame"}), MissionAction::None);  // transient
  EXPECT_EQ(m.onStatus({ServoState::Holding, 0, 40, 1e-4, ""}), MissionAction::None);
  EXPECT_EQ(m.onStatus({ServoState::Converged, 0, 40, 1e-4, ""}), MissionAction::SendTarget);
  EXPECT_EQ(m.currentTarget(), 1);
  EXPECT_EQ(m.onStatus({ServoState::Converged, 0, 40, 1e-4, ""}), MissionAction::None);  // an old status again
  EXPECT_EQ(m.onStatus({ServoState::Finished, 1, 50, 1e-4, ""}), MissionAction::Done);
  EXPECT_TRUE(m.finished());
  const auto r = m.result();
  EXPECT_TRUE(r.ok);
  ASSERT_EQ(r.targets.size(), 2u);
  EXPECT_EQ(r.targets[0].iterations, 40);
  EXPECT_DOUBLE_EQ(r.targets[0].time, 40 * 0.04);
  EXPECT_NEAR(r.targets[0].feature_error_norm, std::sqrt(5) * 1e-4, 1e-15);
  EXPECT_EQ(r.targets[0].constrained_dofs, 5);  // rank of the last frame's L: five features
  ASSERT_EQ(r.trace.size(), 1u);
  EXPECT_EQ(r.trace[0].velocity, Twist::Constant(0.01));  // matched by stamp
  EXPECT_EQ(r.labels.size(), 5u);
}

TEST(MissionRecorder, AnAbandonedTargetOrAnAbortFailsTheRun) {
  MissionRecorder m(twoTargets());
  EXPECT_EQ(m.onStatus(
                {ServoState::Fault, 0, 25, 1.0, std::string(pipeline::kAbandonedPrefix) + "25 consecutive bad frames"}),
            MissionAction::Failed);
  auto r = m.result();
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_FALSE(r.targets[0].converged);
  EXPECT_EQ(r.targets[0].fault, "25 consecutive bad frames");
  MissionRecorder n(twoTargets());
  n.onStatus({ServoState::Servoing, 0, 0, 1.0, ""});  // the servo says SERVOING once, at iteration 0
  for (int i = 0; i < 7; ++i)
    n.onFeatures({1.0 + 0.04 * i, 0, Eigen::VectorXd::Ones(5), n.target(0).s_star, Eigen::VectorXd::Constant(5, 0.1),
                  Eigen::MatrixXd::Identity(5, 6)});
  n.abort("interrupted");
  EXPECT_TRUE(n.finished());
  EXPECT_FALSE(n.result().ok);
  EXPECT_EQ(n.result().targets.at(0).fault, "interrupted");
  EXPECT_EQ(n.result().targets.at(0).iterations, 7) << "the frames servoed before the interruption";
}

TEST(MissionRecorder, ACaptureFunctionReplacesTheScenarioRule) {
  int calls = 0;
  MissionRecorder m(twoTargets(), [&](const config::Scenario& s, const Pose& pose, int) {
    ++calls;
    return pipeline::captureTarget(s.world.phantom, pose, s.servo.featureSet(), 100).sections;
  });
  EXPECT_EQ(calls, 2);
  MissionRecorder exact(twoTargets());
  EXPECT_GT((m.target(0).s_star - exact.target(0).s_star).norm(), 0.0);  // 100 vs 400 points
  EXPECT_LT((m.target(0).s_star - exact.target(0).s_star).norm(), 1e-3);
  EXPECT_THROW(
      MissionRecorder(twoTargets(), [](const config::Scenario&, const Pose&, int) { return std::vector<Contour>{}; }),
      std::runtime_error);
}

}  // namespace
}  // namespace sonoservo::launch
