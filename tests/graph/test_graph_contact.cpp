// Contact and force control through the graph, as a user runs it (`sonoservo launch`): the robot
// approaches the body, its force loop holds the desired force while vision servoes the other five
// components, the mission records robot/wrench into the same results as `sonoservo sim`; a force
// loop that gives up ends the run failed with its reason and the robot at rest. And the hand-eye
// error of the same issue: the simulated robot moves and reports through a wrong estimate, the
// model-free run still converges.
#include "graph_process_support.hpp"
#include "graph_test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace sonoservo::graph_test {
namespace {

namespace fs = std::filesystem;

const std::string kExe = SONOSERVO_EXECUTABLE;
const std::string kBringup = SONOSERVO_BRINGUP_DIR;

fs::path tempDir(const std::string& name) { return freshDir("contact_" + name); }

int run(const std::vector<std::string>& args, const fs::path& log) { return runLogged(kExe, args, log); }

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(std::ifstream(dir / "summary.json")); }

// ellipsoid_contact_force.yaml through the mixed graph (robot on Fast DDS, servo on Cyclone DDS):
// the acceptance figures of the contact issue (force_rms_error <= 0.1 N at 2 N, max_force below
// max) and the number of frames of `sonoservo sim` on the same scenario.
TEST(GraphContact, ForceControlledRunThroughTheMixedGraph) {
  const fs::path dir = tempDir("force"), sim = tempDir("force_sim");
  const std::string scenario = kBringup + "/scenarios/ellipsoid_contact_force.yaml";
  ASSERT_EQ(run({"sim", "--scenario", scenario, "--out", sim.string(), "--no-plots"}, sim / "log.txt"), 0)
      << slurp(sim / "log.txt");
  ASSERT_EQ(run({"launch", kBringup + "/sim_mixed.launch.yaml", "--scenario", scenario, "--domain",
                 std::to_string(graphDomain(18)), "--out", dir.string(), "--no-plots"},
                dir / "log.txt"),
            0)
      << slurp(dir / "log.txt");
  const auto s = summary(dir);
  ASSERT_TRUE(s["ok"].get<bool>()) << s.dump(2);
  const auto& t = s["targets"][0];
  const double rms = t["force_rms_error"].get<double>(), mean = t["force_mean"].get<double>();
  const double max_force = s["max_force"].get<double>();
  const int gi = t["iterations"].get<int>(), si = summary(sim)["targets"][0]["iterations"].get<int>();
  std::cerr << "graph in contact: " << gi << " frames (sim " << si << "), force mean " << mean << " N, rms error "
            << rms << " N, max " << max_force << " N\n";
  EXPECT_TRUE(t["converged"].get<bool>());
  EXPECT_LE(t["feature_error_norm"].get<double>(), 1e-5);
  EXPECT_NEAR(mean, 2.0, 0.02);
  EXPECT_LE(rms, 0.1);
  EXPECT_LT(max_force, 6.0) << "below force.max";
  EXPECT_GT(max_force, 2.0);
  EXPECT_LE(std::abs(gi - si), 8 + 0.25 * si) << "graph " << gi << " vs sim " << si;
  const std::string trace = slurp(dir / "trace.csv");
  EXPECT_NE(trace.substr(0, trace.find('\n')).find(",fx,fy,fz,tx,ty,tz"), std::string::npos)
      << trace.substr(0, trace.find('\n'));
}

// The main job (tools/setup/run-demo.sh): bringup/sim.launch.yaml on its own scenario,
// ellipsoid_contact_bmode.yaml (B-mode images, the snake, in contact at 2 N), with its figures.
// Measured (docs/user-guide.md): 34–91 frames to 1e-3 in the runs measured (the first crossing of 1e-3, close
// to the snake's noise floor of 6e-4–9e-4, so the count varies from run to run; 91 under the test
// suite's load in a fresh clone, 2026-12-22), force 1.99 N, RMS error 0.053 N, max 2.16 N.
TEST(GraphContact, TheDemoRunsInContactOnBmodeImages) {
  const fs::path dir = tempDir("demo");
  ASSERT_EQ(
      run({"launch", kBringup + "/sim.launch.yaml", "--domain", std::to_string(graphDomain(22)), "--out", dir.string()},
          dir / "log.txt"),
      0)
      << slurp(dir / "log.txt");
  const auto s = summary(dir);
  ASSERT_TRUE(s["ok"].get<bool>()) << s.dump(2);
  const auto& t = s["targets"][0];
  std::cerr << "demo: " << t["iterations"] << " frames, |s - s*| " << t["feature_error_norm"] << ", force "
            << t["force_mean"] << " N, rms error " << t["force_rms_error"] << " N, max " << s["max_force"] << " N\n";
  EXPECT_LE(t["feature_error_norm"].get<double>(), 1e-3);
  EXPECT_LE(t["iterations"].get<int>(), 1.15 * 91) << "sim: 46 frames";
  EXPECT_NEAR(t["force_mean"].get<double>(), 2.0, 0.02);
  EXPECT_LE(t["force_rms_error"].get<double>(), 1.2 * 0.053);
  EXPECT_LE(s["max_force"].get<double>(), 1.15 * 2.16);
  for (const char* figure : {"force.png", "feature_errors.png", "velocities.png", "trajectory.png", "contours.png"})
    EXPECT_TRUE(fs::exists(dir / figure)) << figure;
  EXPECT_EQ(slurp(dir / "log.txt").find("did not settle"), std::string::npos) << slurp(dir / "log.txt");
}

// The force loop gives up (the approach finds no body): the run fails with the reason, no target
// was sent, and the robot is at rest.
TEST(GraphContact, ApproachWithoutContactFailsWithTheReason) {
  const fs::path dir = tempDir("no_contact");
  const int status = run({"launch", kBringup + "/sim.launch.yaml", "--scenario",
                          std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_no_contact.yaml", "--domain",
                          std::to_string(graphDomain(19)), "--out", dir.string(), "--single-process", "--no-plots"},
                         dir / "log.txt");
  EXPECT_NE(status, 0) << slurp(dir / "log.txt");
  const auto s = summary(dir);
  EXPECT_FALSE(s["ok"].get<bool>());
  ASSERT_EQ(s["targets"].size(), 1u) << s.dump(2);
  const std::string fault = s["targets"][0]["fault"].get<std::string>();
  EXPECT_NE(fault.find("force loop: no contact force after 10"), std::string::npos) << fault;
  EXPECT_NE(slurp(dir / "log.txt").find("no contact force"), std::string::npos) << slurp(dir / "log.txt");
}

// F1 (curved-line normals) with a hand-eye error of 5 mm and 3 degrees (the acceptance):
// the robot moves its flange and reports the probe through the wrong estimate, the scanner images
// the true probe (sim/probe_pose). To 1e-4 (the start is at 0.6): to 1e-6 the graph took 508 and
// 957 frames in two runs and more than 1500 in another (2026-12-22), the tail depending on frame
// timing; `sonoservo sim` took 594 to 1e-6 on this scenario (2026-12-22).
TEST(GraphContact, ModelFreeConvergesWithAHandEyeError) {
  const fs::path dir = tempDir("hand_eye");
  const std::string scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_curved_line_hand_eye.yaml";
  ASSERT_EQ(run({"launch", kBringup + "/sim_mixed.launch.yaml", "--scenario", scenario, "--domain",
                 std::to_string(graphDomain(23)), "--out", dir.string(), "--no-plots"},
                dir / "log.txt"),
            0)
      << slurp(dir / "log.txt");
  const auto s = summary(dir);
  ASSERT_TRUE(s["ok"].get<bool>()) << s.dump(2);
  const auto& t = s["targets"][0];
  std::cerr << "hand-eye error through the graph: " << t["iterations"] << " frames to 1e-4, |s - s*| "
            << t["feature_error_norm"] << "\n";
  EXPECT_LE(t["feature_error_norm"].get<double>(), 1e-4);
  EXPECT_TRUE(t["converged"].get<bool>());
}

}  // namespace
}  // namespace sonoservo::graph_test
