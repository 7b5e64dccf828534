// Campaigns (components/campaign): starts drawn per run index, the Wilson interval, a small
// campaign end to end with its table, summary and figure, and resuming it.
#include <sonoservo/campaign/campaign_run.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "sonoservo/config/config_error.hpp"
#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/imaging_sim/register.hpp"

namespace sonoservo::campaign {
namespace {

namespace fs = std::filesystem;

CampaignSpec smallSpec() {
  CampaignSpec s;
  s.scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_fast.yaml";  // B1, gain 2, 80 frames
  s.runs = 6;
  s.seed = 11;
  s.position = 0.002;
  s.rotation = 0.05;
  return s;
}

TEST(CampaignStarts, DrawnPerIndexWithinTheRanges) {
  const CampaignSpec s = smallSpec();
  Pose ref;
  ref.translation = {0.01, -0.02, 0.03};
  ref.rotation = rotationFromVector({0.1, 0.2, -0.3});
  for (int i = 0; i < 200; ++i) {
    const DrawnStart d = drawStart(s, ref, i);
    EXPECT_LE((d.pose.translation - ref.translation).cwiseAbs().maxCoeff(), s.position + 1e-15);
    EXPECT_NEAR(rotationDistance(d.pose, ref), d.offsetRotation, 1e-9);
    EXPECT_LE(d.offsetRotation, s.rotation);
    const DrawnStart again = drawStart(s, ref, i);
    EXPECT_EQ(again.pose.translation, d.pose.translation);
    EXPECT_EQ(again.seed, d.seed);
  }
  EXPECT_NE(drawStart(s, ref, 0).pose.translation, drawStart(s, ref, 1).pose.translation);
  CampaignSpec other = s;
  other.seed = 12;
  EXPECT_NE(drawStart(other, ref, 0).pose.translation, drawStart(s, ref, 0).pose.translation);
}

TEST(CampaignSummary, WilsonIntervals) {
  std::vector<RunOutcome> runs(10);
  for (auto& r : runs) r.success = true;
  auto s = summarize(runs);
  EXPECT_DOUBLE_EQ(s.rate, 1.0);
  EXPECT_NEAR(s.low, 0.7225, 1e-4);  // 10 of 10
  EXPECT_DOUBLE_EQ(s.high, 1.0);
  runs.assign(100, {});
  for (int i = 0; i < 50; ++i) runs[i].success = true;
  s = summarize(runs);
  EXPECT_NEAR(s.low, 0.4038, 1e-4);  // 50 of 100
  EXPECT_NEAR(s.high, 0.5962, 1e-4);
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Campaign, RunsTableSummaryFigureAndResume) {
  const fs::path dir = fs::temp_directory_path() / ("sonoservo_campaign_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const CampaignSpec spec = smallSpec();
  CampaignOptions options;
  options.out = dir;
  options.jobs = 2;
  std::atomic<bool> stop{false};
  int lastDone = -1;
  const auto runs = runCampaign(
      spec, options, [&](int done, int) { lastDone = done; }, stop);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(lastDone, 6);
  for (const auto& r : runs) {
    // Five features fix 5 DOF: the runs are judged in feature space (pose not checked).
    EXPECT_TRUE(r.converged) << r.index << ": " << r.fault;
    EXPECT_FALSE(r.poseChecked);
    EXPECT_TRUE(r.success) << r.index << ": " << r.fault;
    EXPECT_GT(r.offsetPosition, 0.0);
  }
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["runs"], 6);
  EXPECT_EQ(summary["successes"], 6);
  EXPECT_TRUE(summary["complete"].get<bool>());
  EXPECT_TRUE(fs::file_size(dir / "success_vs_offset.png") > 5000);
  const std::string table = slurp(dir / "runs.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 2 + 6);  // identity, header, 6 rows

  // Resume: nothing left to run; the rows come back unchanged.
  options.resume = true;
  int calls = 0;
  const auto again = runCampaign(
      spec, options, [&](int, int) { ++calls; }, stop);
  ASSERT_EQ(again.size(), 6u);
  EXPECT_EQ(calls, 1);  // the initial progress only: no run was made
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(again[i].iterations, runs[i].iterations);
  // A longer campaign (same draws) keeps the six and adds two.
  CampaignSpec longer = spec;
  longer.runs = 8;
  calls = 0;
  const auto extended = runCampaign(
      longer, options, [&](int, int) { ++calls; }, stop);
  EXPECT_EQ(extended.size(), 8u);
  EXPECT_EQ(calls, 1 + 2);
  // Another campaign (other draws) refuses this table.
  CampaignSpec other = spec;
  other.seed = 99;
  EXPECT_THROW(runCampaign(other, options, {}, stop), config::ConfigError);
  // Stopped before it starts: nothing run, the summary says it is incomplete.
  stop = true;
  options.resume = false;
  EXPECT_TRUE(runCampaign(spec, options, {}, stop).empty());
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir / "summary.json"))["complete"].get<bool>());
  fs::remove_all(dir);
}

/// The rows of a recorded runs.csv (bench/results/campaigns), by index.
std::map<int, std::vector<std::string>> recordedRows(const fs::path& csv) {
  std::map<int, std::vector<std::string>> rows;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // identity
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    if (c.size() >= 9) rows[std::stoi(c[0])] = c;
  }
  return rows;
}

// The records behind docs/results.md's campaign table: the first runs of every shipped campaign,
// run again, give the recorded outcome (success, convergence, iterations) run for run.
TEST(CampaignRecord, FirstRunsOfEveryShippedCampaignReproduce) {
  estimation_sim::registerNormalSources();  // as the sonoservo executable does: model-free campaigns
  imaging_sim::registerImagingModes();
  const fs::path records = fs::path(SONOSERVO_SOURCE_DIR) / "bench/results/campaigns";
  int campaigns = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SONOSERVO_SOURCE_DIR) / "bringup/campaigns")) {
    const std::string name = entry.path().stem().string();
    ASSERT_TRUE(fs::exists(records / (name + ".csv"))) << name << ": no record (bench/run-campaigns.sh " << name << ")";
    const auto recorded = recordedRows(records / (name + ".csv"));
    CampaignSpec spec = loadCampaignFile(entry.path().string());
    ASSERT_EQ(static_cast<int>(recorded.size()), spec.runs) << name;
    spec.runs = 6;  // the draws of runs 0..5 do not depend on the number of runs
    CampaignOptions options;
    options.out = fs::temp_directory_path() / ("sonoservo_campaign_record_" + std::to_string(getpid()) + "_" + name);
    options.jobs = 2;
    options.plots = false;
    std::atomic<bool> stop{false};
    for (const auto& r : runCampaign(spec, options, {}, stop)) {
      const auto& row = recorded.at(r.index);
      EXPECT_EQ(r.success, row[5] == "1") << name << " run " << r.index << ": " << r.fault;
      EXPECT_EQ(r.converged, row[6] == "1") << name << " run " << r.index;
      EXPECT_EQ(r.iterations, std::stoi(row[8])) << name << " run " << r.index;
    }
    fs::remove_all(options.out);
    ++campaigns;
  }
  EXPECT_GE(campaigns, 2);
}

TEST(CampaignFile, BadKeysAndValuesAreNamed) {
  const fs::path dir = fs::temp_directory_path() / ("sonoservo_campaign_file_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> bad{
      {"runs: 5\n", "scenario: required"},
      {"scenario: x.yaml\nrunz: 5\n", "unknown key 'runz'"},
      {"scenario: x.yaml\nruns: 0\n", "runs: 0 outside"},
      {"scenario: x.yaml\nstart: {position: -1}\n", "start.position"},
      {"scenario: x.yaml\nstart: {around: middle}\n", "start.around"},
      {"scenario: x.yaml\nnoise: {contour_std: [2.0e-4, 1.0e-4]}\n", "noise.contour_std"},
      {"scenario: x.yaml\nsuccess: {position: 0}\n", "success"},
  };
  for (const auto& [text, reason] : bad) {
    std::ofstream(dir / "c.yaml") << text;
    try {
      loadCampaignFile((dir / "c.yaml").string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << text << ": " << e.what();
    }
  }
  std::ofstream(dir / "c.yaml") << "scenario: sub/x.yaml\nruns: 3\nstart: {position: 0.01, rotation: 0.2}\n";
  const auto spec = loadCampaignFile((dir / "c.yaml").string());
  EXPECT_EQ(spec.scenario, (dir / "sub/x.yaml").string());  // relative to the campaign file
  EXPECT_EQ(spec.runs, 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sonoservo::campaign
