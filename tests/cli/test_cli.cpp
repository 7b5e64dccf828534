#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

namespace {

struct RunResult {
  int status;
  std::string out;
};

RunResult run(const std::string& args) {
  const std::string cmd = std::string(SONOSERVO_BIN) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WEXITSTATUS(status), out};
}

std::string source(const std::string& rel) { return std::string(SONOSERVO_SOURCE_DIR) + "/" + rel; }

TEST(Cli, InspectPrintsTheSectionAsJson) {
  const RunResult r = run("inspect --phantom " + source("bringup/phantoms/ellipsoid.yaml") +
                          " --pose 0.002,0,0.004,0.1,-0.2,0.3 --points 200");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["contour"].size(), 200u);
  EXPECT_EQ(j["normals"].size(), 200u);
  EXPECT_GT(j["moments"]["m00"].get<double>(), 0.0);
  for (const char* m : {"m00", "m10", "m01", "m20", "m11", "m02", "m30", "m21", "m12", "m03"})
    EXPECT_TRUE(j["moments"].contains(m)) << m;
  for (const char* f : {"xg", "yg", "alpha", "sqrt_a", "l1", "l1_over_sqrt_a", "phi1", "phi2"})
    EXPECT_TRUE(j["features"].contains(f)) << f;
  EXPECT_TRUE(j["features"]["phi2"].is_null());  // symmetric section: undefined, and said why
  EXPECT_TRUE(j["undefined_features"].contains("phi2"));
  EXPECT_EQ(j["interaction"]["xg"].size(), 6u);
  EXPECT_NEAR(j["interaction"]["xg"][0].get<double>(), -1.0, 1e-9);
}

TEST(Cli, InspectReportsAMissedPhantom) {
  const RunResult r = run("inspect --phantom " + source("bringup/phantoms/ellipsoid.yaml") + " --pose 0,0,0.5,0,0,0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("does not cut"), std::string::npos) << r.out;
  EXPECT_EQ(run("inspect --phantom " + source("bringup/phantoms/ellipsoid.yaml") + " --pose 0,0,nope").status, 2);
}

TEST(Cli, FeaturesOfACsvContourWithNormals) {
  const auto path = std::filesystem::temp_directory_path() / "sonoservo_cli_circle.csv";
  {
    std::ofstream f(path);
    f.precision(17);
    f << "x,y,fx,fy,fz\n";
    for (int k = 0; k < 500; ++k) {  // clockwise on purpose
      const double t = -2 * std::numbers::pi * k / 500;
      f << 0.01 + 0.02 * std::cos(t) << "," << 0.02 * std::sin(t) << "," << std::cos(t) << "," << std::sin(t)
        << ",-0.3\n";
    }
  }
  const RunResult r = run("features --contour " + path.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["features"]["xg"].get<double>(), 0.01, 1e-12);
  EXPECT_GT(j["moments"]["m00"].get<double>(), 0.0);
  EXPECT_TRUE(j["interaction"]["alpha"].is_null());  // a disc has no orientation
  EXPECT_EQ(j["interaction"]["sqrt_a"].size(), 6u);
  {
    std::ofstream f(path);
    f << "0,0\n0.01,0.01\n0.01,0\n0,0.01\n";  // bow tie
  }
  const RunResult bad = run("features --contour " + path.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("self-intersecting"), std::string::npos) << bad.out;
  std::filesystem::remove(path);
}

TEST(Cli, SimWritesSummaryTraceAndPlots) {
  const auto out = std::filesystem::temp_directory_path() / "sonoservo_cli_sim";
  std::filesystem::remove_all(out);
  const RunResult r =
      run("sim --scenario " + source("bringup/scenarios/ellipsoid_model_l1.yaml") + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream summary(out / "summary.json");
  const auto j = nlohmann::json::parse(summary);
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_TRUE(j["targets"][0]["converged"].get<bool>());
  EXPECT_LT(j["targets"][0]["feature_error_norm"].get<double>(), 1e-6);
  // Five features on the ellipsoid fix 5 DOF: the report must not call the pose distance an error.
  EXPECT_EQ(j["targets"][0]["constrained_dofs"].get<int>(), 5);
  EXPECT_NE(r.out.find("these features fix 5 of the 6 DOF, so the pose is free along the other 1"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("pose error"), std::string::npos) << r.out;
  for (const char* png : {"feature_errors.png", "velocities.png", "trajectory.png", "contours.png"})
    EXPECT_GT(std::filesystem::file_size(out / png), 1000u) << png;
  EXPECT_GT(std::filesystem::file_size(out / "trace.csv"), 10000u);
  std::filesystem::remove_all(out);
}

TEST(Cli, BadScenarioNamesTheKey) {
  const auto path = std::filesystem::temp_directory_path() / "sonoservo_cli_bad.yaml";
  {
    std::ofstream(path)
        << "phantom: {shapes: [{type: sphere, radius: 0.02}]}\nprobe: {start_pose: [0,0,0,0,0,0]}\n"
           "targets: [{pose: [0,0,0.001,0,0,0]}]\nfeatures: [xg, yg, sqrt_a]\ncontrol: {gain: 0.7, speed: 2}\n";
  }
  const RunResult r = run("sim --scenario " + path.string() + " --out /tmp/sonoservo_cli_bad_out --no-plots");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("control.speed"), std::string::npos) << r.out;
  std::filesystem::remove(path);
}

}  // namespace
