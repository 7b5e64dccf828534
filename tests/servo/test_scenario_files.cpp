// Scenario files: every shipped scenario loads, and bad files give errors that name the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sonoservo/config/scenario.hpp"

namespace sonoservo::sim {
// The scenario types live in the configuration library.
using config::ConfigError;
using config::loadScenarioFile;
using config::Scenario;
using config::scenarioFromYaml;
namespace {

const char* kValid = R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04]}
probe: {start_pose: [0.002, 0, 0.004, 0.1, -0.2, 0.1]}
targets: [{pose: [0, 0, 0.002, 0, 0.1, 0]}]
features: [xg, yg, alpha, sqrt_a, l1]
control: {gain: 0.7, period: 0.04, max_iterations: 100, tolerance: 1.0e-5}
)";

std::string errorOf(const std::string& yaml) {
  try {
    scenarioFromYaml(YAML::Load(yaml));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string withReplaced(const std::string& from, const std::string& to) {
  std::string s = kValid;
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(ScenarioFile, ValidFileLoads) {
  const Scenario s = scenarioFromYaml(YAML::Load(kValid));
  EXPECT_EQ(s.servo.feature_names.size(), 5u);
  EXPECT_DOUBLE_EQ(s.servo.control.law.gain, 0.7);
  EXPECT_EQ(s.servo.contour_points, 400);
  EXPECT_EQ(s.servo.normals, config::NormalSource::Model);
}

// The probe frame's origin is the centre of the transducer face, Y axial into the tissue: by
// default an image spans x in [-width/2, width/2], y in [0, depth]; `origin` overrides it.
TEST(ScenarioFile, TheDefaultImageLiesBelowTheFace) {
  const std::string binary = std::string(kValid) + "imaging: binary\n";
  const auto geometry = [](const std::string& yaml) {
    return scenarioFromYaml(YAML::Load(yaml)).world.probe_image.geometry;
  };
  const auto sized = geometry(binary + "probe_image: {width: 0.05, depth: 0.08, pixels: [500, 400]}\n");
  EXPECT_DOUBLE_EQ(sized.origin.x(), -0.025);
  EXPECT_DOUBLE_EQ(sized.origin.y(), 0.0);
  EXPECT_NEAR(sized.pixelToProbe(0, 399).y(), 0.08 - sized.spacing_y, 1e-12);  // the deepest row
  const auto unsized = geometry(binary);                                       // no probe_image: ImageGeometry's pixels
  EXPECT_DOUBLE_EQ(unsized.origin.x(), -unsized.width() / 2);
  EXPECT_DOUBLE_EQ(unsized.origin.y(), 0.0);
  const auto moved = geometry(binary + "probe_image: {width: 0.05, depth: 0.08, origin: [-0.025, -0.04]}\n");
  EXPECT_DOUBLE_EQ(moved.origin.y(), -0.04);
}

TEST(ScenarioFile, ErrorsNameTheKey) {
  EXPECT_NE(errorOf(std::string(kValid) + "colour: red\n").find("colour: unknown key"), std::string::npos);
  EXPECT_NE(errorOf(withReplaced("gain: 0.7", "gian: 0.7")).find("control.gian"), std::string::npos);
  EXPECT_NE(errorOf(withReplaced("gain: 0.7", "gain: fast")).find("control.gain"), std::string::npos);
  EXPECT_NE(errorOf(withReplaced("gain: 0.7", "gain: -1")).find("control.gain"), std::string::npos);
  EXPECT_NE(errorOf(withReplaced("probe: {start_pose: [0.002, 0, 0.004, 0.1, -0.2, 0.1]}", "")).find("probe: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(withReplaced("[0.002, 0, 0.004, 0.1, -0.2, 0.1]", "[0.002, 0, 0.004]")).find("probe.start_pose"),
            std::string::npos);
  EXPECT_NE(errorOf(withReplaced("sqrt_a", "area")).find("unknown feature 'area'"), std::string::npos);
  EXPECT_NE(errorOf(withReplaced("type: ellipsoid", "type: cube")).find("phantom"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "normals: magic\n").find("normals"), std::string::npos);
  EXPECT_NE(errorOf(withReplaced("targets: [{pose: [0, 0, 0.002, 0, 0.1, 0]}]", "targets: []")).find("targets"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "noise: {contour_std: -1}\n").find("noise.contour_std"), std::string::npos);
  // Sizes from the file are bounded before anything is allocated from them.
  const std::string binary = std::string(kValid) + "imaging: binary\n";
  EXPECT_EQ(errorOf(binary + "probe_image: {pixels: [8192, 16]}\n"), "");
  EXPECT_NE(errorOf(binary + "probe_image: {pixels: [8193, 16]}\n").find("probe_image.pixels: expected 16 .. 8192"),
            std::string::npos);
  EXPECT_NE(errorOf(binary + "probe_image: {pixels: [1.0e30, 100]}\n").find("probe_image.pixels"), std::string::npos);
  EXPECT_EQ(errorOf(std::string(kValid) + "contour_points: 100000\n"), "");
  EXPECT_NE(errorOf(std::string(kValid) + "contour_points: 100001\n").find("contour_points: at most 100000"),
            std::string::npos);
}

// The graph's servo, estimation and segmentation read only the servo's part: a file without a
// world (what a deployment with a real scanner and arm gives them) loads as a servo file and is
// refused as a whole scenario.
TEST(ScenarioFile, AServoFileNeedsNoWorld) {
  const char* servo_only = R"(
targets: [{pose: [0, 0, 0.002, 0, 0.1, 0]}, {pose: [0, 0, 0, 0, 0, 0], hold: 5}]
features: [xg, yg, alpha, sqrt_a, l1]
normals: curved_line
excitation: {velocity: [0, 0, 0.002, 0.05, 0, 0], iterations: 40}
control: {gain: 0.7, tolerance: 1.0e-5}
)";
  const Scenario s = scenarioFromYaml(YAML::Load(servo_only), "servo", ".", config::ScenarioPart::Servo);
  EXPECT_FALSE(s.world.hasPhantom());
  EXPECT_EQ(s.servo.normals, config::NormalSource::CurvedLine);
  ASSERT_TRUE(s.servo.estimator.has_value());
  EXPECT_EQ(s.servo.estimator->resampling.point_count, 400);
  EXPECT_EQ(s.targets.size(), 2u);
  EXPECT_EQ(s.targets[1].hold_iterations, 5);
  EXPECT_DOUBLE_EQ(s.servo.control.law.gain, 0.7);
  EXPECT_NE(errorOf(servo_only).find("phantom: missing"), std::string::npos);
  // Given keys are validated either way; a model normal source is left to the component using it.
  try {
    scenarioFromYaml(YAML::Load(std::string(servo_only) + "noise: {contour_std: -1}\n"), "servo", ".",
                     config::ScenarioPart::Servo);
    ADD_FAILURE() << "a bad key passed";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("noise.contour_std"), std::string::npos);
  }
  std::string model = servo_only;
  model.replace(model.find("normals: curved_line"), 20, "normals: model");
  model.replace(model.find("excitation:"), 0, "# ");
  EXPECT_EQ(scenarioFromYaml(YAML::Load(model), "servo", ".", config::ScenarioPart::Servo).servo.normals,
            config::NormalSource::Model);
}

TEST(ScenarioFile, MalformedYamlIsReported) {
  const auto path = std::filesystem::temp_directory_path() / "sonoservo_malformed.yaml";
  { std::ofstream(path) << "phantom: [unclosed\n  probe: {"; }
  try {
    loadScenarioFile(path.string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos);
  }
  std::filesystem::remove(path);
  EXPECT_THROW(loadScenarioFile("/nonexistent/scenario.yaml"), ConfigError);
}

TEST(ScenarioFile, EveryShippedScenarioLoads) {
  const std::filesystem::path dir = std::filesystem::path(SONOSERVO_SOURCE_DIR) / "bringup" / "scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    try {
      loadScenarioFile(entry.path().string());
    } catch (const ConfigError& e) {
      // Scenarios for optional modes not in this build are allowed to say so.
      EXPECT_NE(std::string(e.what()).find("not available"), std::string::npos) << entry.path() << ": " << e.what();
    }
    ++count;
  }
  EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace sonoservo::sim
