// Imaging sources in the simulator (issue #5): volumes as image sources, binary images, s*
// captured through the imaging path, animation frames, and bad input through `sonoservo sim`.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/imaging/volume_generators.hpp"
#include "sonoservo/imaging/volume_io.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/results/result_files.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
// The scenario types live in the configuration library.
using config::ConfigError;
using config::loadScenarioFile;
using config::Scenario;
using config::scenarioFromYaml;
namespace {

namespace fs = std::filesystem;

void registerModes() {
  estimation_sim::registerNormalSources();
  imaging_sim::registerImagingModes();
}

std::string source(const std::string& rel) { return std::string(SONOSERVO_SOURCE_DIR) + "/" + rel; }

struct RunResult {
  int status;
  std::string out;
};

RunResult runCli(const std::string& args) {
  const std::string cmd = std::string(SONOSERVO_BIN) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WEXITSTATUS(status), out};
}

// A scratch folder per test, removed afterwards.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) : path_(fs::temp_directory_path() / ("sonoservo_g4_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& file, const std::string& text) const {
    std::ofstream(path_ / file) << text;
    return path_ / file;
  }

 private:
  fs::path path_;
};

// A small label volume scene: 40 x 40 mm images, 0.2 mm pixels, model-free normals.
std::string labelVolumeScenario(const std::string& volume, const std::string& extra = "") {
  return "volume: " + volume +
         "\nprobe: {start_pose: [0.001, 0.0, 0.001, 0.02, 0.0, 0.0]}\n"
         "targets: [{pose: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]}]\n"
         "features: [xg, yg, alpha, sqrt_a, l1]\n"
         "normals: curved_line\n"
         "excitation: {velocity: [0, 0, 0.002, 0, 0, 0], iterations: 20}\n"
         "control: {gain: 0.7, max_iterations: 60, tolerance: 1.0e-4, run_to_horizon: true}\n"
         "imaging: binary\n"
         "probe_image: {width: 0.04, depth: 0.04, pixels: [200, 200], origin: [-0.02, 0.005]}\n" +
         extra;
}

// A tilted ellipsoid (semi-axes 10, 7, 12 mm) at (0, 25, 0) mm as a 0/1 label volume, 0.4 mm voxels.
fs::path writeEllipsoidLabelVolume(const fs::path& file) {
  imaging::VolumeBox box;
  box.spacing = 0.4e-3;
  const Pose world_T_shape = Pose::fromVector(Vector6d((Vector6d() << 0, 0.025, 0, 0.1, 0.15, 0.4).finished()));
  const imaging::FunctionField field([&](const Eigen::Vector3d& p) {
    return imaging::ellipsoidField(p, Eigen::Vector3d(0.010, 0.007, 0.012), world_T_shape);
  });
  imaging::saveVolume(imaging::makeLabelVolume(field, box), file.string());
  return file;
}

TEST(ImagingSources, LabelVolumeFileIsResolvedNextToTheScenarioAndImaged) {
  registerModes();
  ScratchDir dir("label_file");
  writeEllipsoidLabelVolume(dir.path() / "ellipsoid.nrrd");
  const auto yaml = dir.write("s.yaml", labelVolumeScenario("{file: ellipsoid.nrrd, kind: labels}"));
  const Scenario s = loadScenarioFile(yaml.string());
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].fault.empty()) << r.targets[0].fault;
  // No phantom: s* comes from the image only, and no normal error can be judged.
  EXPECT_EQ(r.targets[0].exact_desired_features.size(), 0);
  EXPECT_EQ(r.targets[0].desired_features.size(), 5);
  EXPECT_TRUE(std::isnan(r.targets[0].final_normal_error_mean_deg));
  EXPECT_LT(r.targets[0].feature_error_norm, 0.2 * r.trace.front().error.norm());
}

TEST(ImagingSources, LabelVolumeRenderedAsBModeIsTrackedFromTheSeedPoint) {
  registerModes();
  ScratchDir dir("label_bmode");
  writeEllipsoidLabelVolume(dir.path() / "ellipsoid.nrrd");
  std::string text = labelVolumeScenario("{file: ellipsoid.nrrd, kind: labels}");
  text.replace(text.find("imaging: binary"), 15, "imaging: bmode");
  text.replace(text.find("origin: [-0.02, 0.005]}"), 23, "origin: [-0.02, 0.005], seed_point: [0.0, 0.025]}");
  // Start 4 mm off laterally: the snake's floor on these 0.2 mm pixels is about 0.25 mm, so a 1 mm
  // start would leave too little of the centroid error to see it shrink.
  text.replace(text.find("start_pose: [0.001,"), 20, "start_pose: [0.004,");
  const Scenario s = loadScenarioFile(dir.write("s.yaml", text).string());
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].fault.empty()) << r.targets[0].fault;
  for (const auto& row : r.trace) EXPECT_EQ(row.status.rfind("fault", 0), std::string::npos) << row.status;
  EXPECT_LT(r.targets[0].feature_error.head<2>().norm(), 0.3 * r.trace.front().error.head<2>().norm());
}

TEST(ImagingSources, MissingVolumeWithAGenerateSpecIsWrittenOnceThenReused) {
  registerModes();
  ScratchDir dir("generate");
  const auto yaml = dir.write(
      "s.yaml",
      labelVolumeScenario("{file: cache/asym.mha, kind: labels, generate: {shape: asymmetric, spacing: 4.0e-4}}"));
  const Scenario s = loadScenarioFile(yaml.string());
  (void)makeDefaultPerception(s);
  ASSERT_TRUE(fs::exists(dir.path() / "cache/asym.mha"));
  const auto written = fs::last_write_time(dir.path() / "cache/asym.mha");
  (void)makeDefaultPerception(s);
  EXPECT_EQ(fs::last_write_time(dir.path() / "cache/asym.mha"), written);
}

TEST(ImagingSources, BadVolumeFilesFailWithExitStatusTwoAndNameTheProblem) {
  ScratchDir dir("bad_volume");
  const fs::path good = writeEllipsoidLabelVolume(dir.path() / "good.mha");
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir.path() / "truncated.mha", std::ios::binary) << bytes.substr(0, bytes.size() - 1000);
  dir.write("bad_header.mha",
            "ObjectType = Image\nNDims = 3\nDimSize = 10 ten 10\nElementType = MET_UCHAR\n"
            "ElementDataFile = LOCAL\n");
  const struct {
    std::string volume, expected;
  } cases[] = {
      {"{file: missing.mha, kind: labels}", "does not exist"},
      {"{file: truncated.mha, kind: labels}", "truncated.mha"},
      {"{file: bad_header.mha, kind: labels}", "bad_header.mha"},
      {"{file: good.mha, kind: pixels}", "volume.kind"},
      {"{file: good.mha, kind: labels, generate: {shape: cube}}", "volume.generate.shape"},
      {"{kind: labels}", "volume: give a file"},
  };
  for (const auto& c : cases) {
    const auto yaml = dir.write("s.yaml", labelVolumeScenario(c.volume));
    const RunResult r =
        runCli("sim --scenario " + yaml.string() + " --out " + (dir.path() / "out").string() + " --no-plots");
    EXPECT_EQ(r.status, 2) << c.volume << "\n" << r.out;
    EXPECT_NE(r.out.find("volume"), std::string::npos) << c.volume << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.volume << "\n" << r.out;
  }
}

TEST(ImagingSources, BadProbeImageGeometryAndSeedsFailWithExitStatusTwo) {
  ScratchDir dir("bad_geometry");
  writeEllipsoidLabelVolume(dir.path() / "ellipsoid.nrrd");
  const std::string volume = "{file: ellipsoid.nrrd, kind: labels}";
  const struct {
    std::string yaml, expected;
  } cases[] = {
      {"probe_image: {width: 0.04, depth: 0.04, pixels: [8, 8]}\n", "probe_image.pixels"},
      {"probe_image: {width: -0.04, depth: 0.04, pixels: [200, 200]}\n", "probe_image.width"},
      {"probe_image: {width: 0.04, depth: 0.04, pixels: [200]}\n", "probe_image.pixels"},
      {"probe_image: {width: 0.04, depth: 0.04, pixels: [200, 200], origin: [-0.02, 0.005], zoom: 2}\n",
       "probe_image.zoom"},
      {"probe_image: {width: 0.04, depth: 0.04, pixels: [200, 200], edge_px: -1}\n", "probe_image.edge_px"},
      // Edge ramps are drawn from the phantom's field; a label volume has none.
      {"probe_image: {width: 0.04, depth: 0.04, pixels: [200, 200], origin: [-0.02, 0.005], edge_px: 3}\n",
       "probe_image.edge_px"},
      // Seed outside the object: at the image corner, far from the section.
      {"probe_image: {width: 0.04, depth: 0.04, pixels: [200, 200], origin: [-0.02, 0.005], seed_point: [-0.019, "
       "0.006]}\n",
       "seed outside the object"},
  };
  for (const auto& c : cases) {
    std::string text = labelVolumeScenario(volume);
    text = text.substr(0, text.find("probe_image:")) + c.yaml;
    const auto yaml = dir.write("s.yaml", text);
    const RunResult r =
        runCli("sim --scenario " + yaml.string() + " --out " + (dir.path() / "out").string() + " --no-plots");
    EXPECT_EQ(r.status, 2) << c.yaml << r.out;
    EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.yaml << r.out;
  }
}

// F1 (model-free, curved line) on binary images of 0.16 mm pixels towards s* of the exact section
// (capture: exact, as the graph's servo does for a target pose): from hard one-pixel edges the
// loop floors above the scenario's 1e-6 tolerance; from ramped edges (probe_image.edge_px) it
// reaches it, as from exact contours.
TEST(ImagingSources, RampedEdgesLetModelFreeServoingReachExactContourTolerances) {
  registerModes();
  auto run = [](double edge_px) {
    YAML::Node root = YAML::LoadFile(source("bringup/scenarios/ellipsoid_curved_line.yaml"));
    root["imaging"] = "binary";
    // Centred on the probe origin (not the default y in [0, depth]): the ellipsoid sits at the origin.
    root["probe_image"] = YAML::Load("{width: 0.1024, depth: 0.0768, pixels: [640, 480], origin: [-0.0512, -0.0384]}");
    root["probe_image"]["edge_px"] = edge_px;
    root["capture"] = "exact";
    root["control"]["max_iterations"] = 650;
    return runScenario(scenarioFromYaml(root));
  };
  const SimulationResult hard = run(0.0), ramped = run(3.0);
  ASSERT_TRUE(hard.error.empty() && ramped.error.empty()) << hard.error << ramped.error;
  EXPECT_TRUE(ramped.targets[0].converged) << ramped.targets[0].feature_error_norm;
  EXPECT_LE(ramped.targets[0].feature_error_norm, 1e-6);
  EXPECT_FALSE(hard.targets[0].converged);
  EXPECT_GT(hard.targets[0].feature_error_norm, 3e-6);
}

TEST(ImagingSources, BModeSeedOutsideTheObjectIsAConfigError) {
  registerModes();
  YAML::Node root = YAML::LoadFile(source("bringup/scenarios/ellipsoid_model_l1_bmode.yaml"));
  root["probe_image"]["seed_point"] = std::vector<double>{0.035, 0.075};  // speckle near the deep corner
  const Scenario s = scenarioFromYaml(root);
  EXPECT_THROW(runScenario(s), ConfigError);
}

// The object is pushed out of the image by the open loop: the first bad frame stops the probe,
// which then stays still (fault frames) until the target is abandoned; it never keeps moving.
void expectHoldsStillOnceLost(const std::string& imaging) {
  registerModes();
  YAML::Node root = YAML::Load(
      "phantom: {shapes: [{type: sphere, radius: 0.008}]}\n"
      "probe: {start_pose: [0, 0, 0, 0, 0, 0]}\n"
      "targets: [{pose: [0, 0, 0.001, 0, 0, 0]}]\n"
      "features: [xg, yg, sqrt_a]\n"
      "excitation: {velocity: [0.05, 0, 0, 0, 0, 0], iterations: 20}\n"
      "control: {gain: 0.7, max_iterations: 100, tolerance: 1.0e-5}\n"
      "probe_image: {width: 0.04, depth: 0.04, pixels: [320, 320], origin: [-0.02, -0.02]}\n");  // sphere at the origin
  root["imaging"] = imaging;
  const SimulationResult r = runScenario(scenarioFromYaml(root));
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.targets[0].fault.empty());
  std::size_t first_fault = r.trace.size();
  for (std::size_t i = 0; i < r.trace.size(); ++i)
    if (r.trace[i].status.rfind("fault", 0) == 0) {
      first_fault = i;
      break;
    }
  ASSERT_LT(first_fault, 20u) << "the section should leave the image during the open loop";
  EXPECT_GT(first_fault, 2u);
  for (std::size_t i = first_fault; i < r.trace.size(); ++i) {
    EXPECT_EQ(r.trace[i].velocity.norm(), 0.0) << i;
    EXPECT_EQ(r.trace[i].pose, r.trace[first_fault].pose) << i;
  }
  EXPECT_EQ(r.trace.size() - first_fault, 20 - first_fault + 25);  // rest of the open loop + 25 fault frames
}

TEST(ImagingSources, BinaryObjectLeavingTheImageHoldsTheProbeStill) { expectHoldsStillOnceLost("binary"); }
TEST(ImagingSources, BModeObjectLeavingTheImageHoldsTheProbeStill) { expectHoldsStillOnceLost("bmode"); }

TEST(ImagingSources, DesiredFeaturesComeFromTheTargetImageAndBothAreRecorded) {
  registerModes();
  Scenario s = loadScenarioFile(source("bringup/scenarios/ellipsoid_model_l1_bmode.yaml"));
  s.servo.capture = config::Capture::Image;
  s.servo.control.max_iterations = 150;
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& t = r.targets.at(0);
  ASSERT_EQ(t.desired_features.size(), 5);
  ASSERT_EQ(t.exact_desired_features.size(), 5);
  const Eigen::VectorXd snake_bias = t.desired_features - t.exact_desired_features;
  EXPECT_GT(snake_bias.head<2>().norm(), 0.0);     // a segmented s*, not the exact one
  EXPECT_LT(snake_bias.head<2>().norm(), 0.5e-3);  // ... of the same section (centroid within 0.5 mm)
  EXPECT_EQ(r.trace.back().s_star, t.desired_features);
  const std::string json = summaryJson(r);
  EXPECT_NE(json.find("\"desired_features\""), std::string::npos);
  EXPECT_NE(json.find("\"exact_desired_features\""), std::string::npos);
}

TEST(ImagingSources, ContourScenariosKeepTheExactDesiredFeatures) {
  const Scenario s = loadScenarioFile(source("bringup/scenarios/ellipsoid_model_l1.yaml"));
  EXPECT_EQ(s.servo.capture, config::Capture::Exact);
  YAML::Node root = YAML::LoadFile(source("bringup/scenarios/ellipsoid_model_l1.yaml"));
  root["capture"] = "image";
  EXPECT_THROW(scenarioFromYaml(root), ConfigError);  // exact sections form no image
}

TEST(ImagingSources, FramesOptionWritesOnePicturePerFrame) {
  ScratchDir dir("frames");
  std::string text = labelVolumeScenario("{generate: {shape: asymmetric, spacing: 4.0e-4}, kind: labels}");
  const auto yaml = dir.write("s.yaml", text);
  const RunResult r = runCli("sim --scenario " + yaml.string() + " --out " + (dir.path() / "out").string() +
                             " --no-plots --frames " + (dir.path() / "frames").string());
  ASSERT_LE(r.status, 1) << r.out;
  const auto summary = nlohmann::json::parse(std::ifstream(dir.path() / "out/summary.json"));
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(dir.path() / "frames")) pngs += e.path().extension() == ".png" ? 1 : 0;
  std::ifstream trace(dir.path() / "out/trace.csv");
  std::size_t rows = 0;
  for (std::string line; std::getline(trace, line);) ++rows;
  std::size_t faults = 0;
  trace.clear();
  trace.seekg(0);
  for (std::string line; std::getline(trace, line);) faults += line.find("fault:") != std::string::npos ? 1 : 0;
  EXPECT_EQ(pngs, rows - 1 - faults);  // every frame of the trace (header excluded) but refused ones
  EXPECT_GT(pngs, 60u);
  EXPECT_TRUE(fs::exists(dir.path() / "frames/frame_00000.png"));
  EXPECT_GT(fs::file_size(dir.path() / "frames/frame_00000.png"), 2000u);
  const RunResult contour =
      runCli("sim --scenario " + source("bringup/scenarios/ellipsoid_model_l1.yaml") + " --out " +
             (dir.path() / "out2").string() + " --no-plots --frames " + (dir.path() / "f2").string());
  EXPECT_EQ(contour.status, 2) << contour.out;
  EXPECT_NE(contour.out.find("--frames"), std::string::npos) << contour.out;
  (void)summary;
}

}  // namespace
}  // namespace sonoservo::sim
