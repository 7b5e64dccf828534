// Runs every shipped scenario through the `sonoservo` executable (`sim`, DDS-free, faster than real
// time) and asserts the figures docs/results.md states for it (scenario_expectations.cpp).
#include "scenario_expectations.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

using sonoservo::testing::ScenarioExpectation;
using sonoservo::testing::shippedScenarioExpectations;
namespace fs = std::filesystem;

const fs::path scenarioDir = fs::path(SONOSERVO_SOURCE_DIR) / "bringup" / "scenarios";

struct SimRun {
  int status = -1;
  std::string output;
  double seconds = 0;
};

SimRun runSim(const fs::path& scenario, const fs::path& out) {
  const std::string command = std::string(SONOSERVO_BIN) + " sim --no-plots --scenario '" + scenario.string() +
                              "' --out '" + out.string() + "' 2>&1";
  const auto start = std::chrono::steady_clock::now();
  SimRun run;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (pipe && fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pipe ? pclose(pipe) : -1;
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

/// The named columns of the first data row of trace.csv.
double firstRowValue(const fs::path& trace, const std::string& column) {
  std::ifstream in(trace);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::stringstream names(header), values(row);
  for (std::string name, value; std::getline(names, name, ',') && std::getline(values, value, ',');)
    if (name == column) return std::stod(value);
  ADD_FAILURE() << "no column " << column << " in " << trace;
  return NAN;
}

/// trace.csv as columns of numbers (the non-numeric phase and status columns are NaN).
struct Trace {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> phases;  ///< the phase column of each row (excitation, servo, hold)
  int column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  }
};

Trace readTrace(const fs::path& file) {
  Trace trace;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) trace.names.push_back(name);
  const int phase = trace.column("phase");
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream values(line);
    for (std::string value; std::getline(values, value, ',');) {
      if (static_cast<int>(row.size()) == phase) trace.phases.push_back(value);
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      row.push_back(end != value.c_str() ? v : NAN);
    }
    trace.rows.push_back(std::move(row));
  }
  return trace;
}

/// RMS of error_<feature> over the last `rows` trace rows of target k.
double floorRms(const Trace& trace, std::size_t k, const std::string& feature, int rows) {
  const int target = trace.column("target"), error = trace.column("error_" + feature);
  if (target < 0 || error < 0) {
    ADD_FAILURE() << "trace.csv has no column target or error_" << feature;
    return NAN;
  }
  std::vector<double> values;
  for (const auto& row : trace.rows)
    if (static_cast<int>(row.size()) > error && row[target] == static_cast<double>(k)) values.push_back(row[error]);
  if (static_cast<int>(values.size()) < rows) {
    ADD_FAILURE() << "target " << k << " has " << values.size() << " trace rows, fewer than " << rows;
    return NAN;
  }
  double sum = 0;
  for (auto it = values.end() - rows; it != values.end(); ++it) sum += *it * *it;
  return std::sqrt(sum / rows);
}

/// The commanded velocity (linear: vx, vy, vz; angular: wx, wy, wz) of target k's servo rows.
std::vector<std::array<double, 3>> servoVelocities(const Trace& trace, std::size_t k, bool angular) {
  const int target = trace.column("target"), first = trace.column(angular ? "wx" : "vx");
  std::vector<std::array<double, 3>> out;
  if (target < 0 || first < 0) {
    ADD_FAILURE() << "trace.csv has no column target or vx/wx";
    return out;
  }
  for (std::size_t r = 0; r < trace.rows.size(); ++r)
    if (trace.rows[r][target] == static_cast<double>(k) && r < trace.phases.size() && trace.phases[r] == "servo")
      out.push_back({trace.rows[r][first], trace.rows[r][first + 1], trace.rows[r][first + 2]});
  return out;
}

/// Largest speed (norm of the linear or angular velocity) of target k's servo rows: the thesis's
/// transients and divergences.
double peakSpeed(const Trace& trace, std::size_t k, bool angular) {
  double peak = 0;
  for (const auto& v : servoVelocities(trace, k, angular)) peak = std::max(peak, std::hypot(v[0], v[1], v[2]));
  return peak;
}

/// RMS of the frame-to-frame change of the velocity over target k's servo rows: how shaky it is.
double velocityJerkRms(const Trace& trace, std::size_t k, bool angular) {
  const auto v = servoVelocities(trace, k, angular);
  double sum = 0;
  for (std::size_t r = 1; r < v.size(); ++r)
    sum += std::pow(v[r][0] - v[r - 1][0], 2) + std::pow(v[r][1] - v[r - 1][1], 2) + std::pow(v[r][2] - v[r - 1][2], 2);
  return v.size() > 1 ? std::sqrt(sum / static_cast<double>(v.size() - 1)) : NAN;
}

void expectWithin(double value, const std::pair<double, double>& range, const char* what) {
  EXPECT_GE(value, range.first) << what;
  EXPECT_LE(value, range.second) << what;
}

double featureError(const nlohmann::json& summary, const nlohmann::json& target, const std::string& feature) {
  const auto& labels = summary.at("features");
  const auto it = std::find(labels.begin(), labels.end(), feature);
  if (it == labels.end()) return NAN;
  return target.at("feature_error").at(static_cast<std::size_t>(it - labels.begin())).get<double>();
}

class ScenarioRun : public ::testing::TestWithParam<ScenarioExpectation> {};

TEST_P(ScenarioRun, ReproducesItsFigures) {
  const ScenarioExpectation& e = GetParam();
  // SONOSERVO_SCENARIO_RUNS=DIR checks the results of earlier runs (DIR/<name>/summary.json and
  // trace.csv, e.g. of a sanitizer build's `sonoservo sim`) instead of running the scenario.
  const char* previous = std::getenv("SONOSERVO_SCENARIO_RUNS");
  const fs::path out =
      previous ? fs::path(previous) / e.name
               : fs::temp_directory_path() / ("sonoservo_scenario_" + e.name + "_" + std::to_string(getpid()));
  SimRun run{e.ok ? 0 : 1, "(earlier run in " + out.string() + ")", 0};
  if (!previous) {
    fs::remove_all(out);
    run = runSim(scenarioDir / (e.name + ".yaml"), out);
  }
  std::cout << e.name << ": sonoservo sim took " << run.seconds << " s (exit " << run.status << ")\n";
  RecordProperty("seconds", std::to_string(run.seconds));
  ASSERT_EQ(run.status, e.ok ? 0 : 1) << run.output;
  std::ifstream in(out / "summary.json");
  ASSERT_TRUE(in.good()) << "no summary.json\n" << run.output;
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary.at("ok").get<bool>(), e.ok);
  const auto& targets = summary.at("targets");
  ASSERT_EQ(targets.size(), e.targets.size());
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const auto& t = targets[k];
    const auto& b = e.targets[k];
    SCOPED_TRACE("target " + std::to_string(k) + ": " + t.dump());
    const int iterations = t.at("iterations").get<int>();
    std::cout << "  target " << k << ": iterations " << iterations << ", |e| " << t.at("feature_error_norm")
              << ", position " << t.value("position_error", nlohmann::json()) << " m, rotation "
              << t.value("rotation_error", nlohmann::json()) << " rad, normals mean "
              << t.value("normal_error_mean_deg", nlohmann::json()) << " deg\n";
    EXPECT_EQ(t.at("converged").get<bool>(), b.converged);
    // Every shipped section is asymmetric enough that L has full row rank: 5 features fix 5 DOF, 6 fix 6.
    if (t.contains("constrained_dofs")) {
      EXPECT_EQ(t.at("constrained_dofs").get<int>(), std::min<int>(6, static_cast<int>(summary.at("features").size())));
    }
    EXPECT_GE(iterations, b.minIterations);
    EXPECT_LE(iterations, b.maxIterations);
    EXPECT_LE(t.at("feature_error_norm").get<double>(), b.maxFeatureErrorNorm);
    if (b.minFeatureErrorNorm) {
      EXPECT_GE(t.at("feature_error_norm").get<double>(), *b.minFeatureErrorNorm);
    }
    if (b.maxPositionError) {
      EXPECT_LE(t.at("position_error").get<double>(), *b.maxPositionError);
    }
    if (b.minPositionError) {
      EXPECT_GE(t.at("position_error").get<double>(), *b.minPositionError);
    }
    if (b.maxRotationError) {
      EXPECT_LE(t.at("rotation_error").get<double>(), *b.maxRotationError);
    }
    if (b.maxNormalErrorMeanDeg) {
      EXPECT_LE(t.at("normal_error_mean_deg").get<double>(), *b.maxNormalErrorMeanDeg);
    }
    if (b.minNormalErrorMeanDeg) {
      EXPECT_GE(t.at("normal_error_mean_deg").get<double>(), *b.minNormalErrorMeanDeg);
    }
    if (b.forceMean) {
      EXPECT_GE(t.at("force_mean").get<double>(), b.forceMean->first);
      EXPECT_LE(t.at("force_mean").get<double>(), b.forceMean->second);
    }
    if (b.maxForceRmsError) {
      EXPECT_LE(t.at("force_rms_error").get<double>(), *b.maxForceRmsError);
    }
    if (b.maxForce) {
      EXPECT_LE(t.at("max_force").get<double>(), *b.maxForce);
    }
    if (b.maxTrackingErrorRms) {
      EXPECT_LE(t.at("tracking_error_rms").get<double>(), *b.maxTrackingErrorRms);
    }
    if (b.maxCentroidError) {
      EXPECT_LE(std::hypot(featureError(summary, t, "xg"), featureError(summary, t, "yg")), *b.maxCentroidError);
    }
    // trace.csv is read once per target, only when a bound needs it.
    const bool motion = b.peakLinearSpeed || b.peakAngularSpeed || b.angularJerkRms;
    const Trace trace = motion || !b.floors.empty() ? readTrace(out / "trace.csv") : Trace{};
    if (motion) {
      const double v = peakSpeed(trace, k, false), w = peakSpeed(trace, k, true);
      const double jerk = velocityJerkRms(trace, k, true);
      std::cout << "  target " << k << " peak speed " << v << " m/s, " << w << " rad/s; angular jerk RMS " << jerk
                << " rad/s per frame\n";
      if (b.peakLinearSpeed) expectWithin(v, *b.peakLinearSpeed, "peak linear speed");
      if (b.peakAngularSpeed) expectWithin(w, *b.peakAngularSpeed, "peak angular speed");
      if (b.angularJerkRms) expectWithin(jerk, *b.angularJerkRms, "angular jerk RMS");
    }
    if (!b.floors.empty()) {
      for (const auto& f : b.floors) {
        const double rms = floorRms(trace, k, f.feature, b.floorRows);
        std::cout << "  target " << k << " floor " << f.feature << " " << rms << " (last " << b.floorRows << " rows)\n";
        EXPECT_LE(rms, f.maxRms) << f.feature;
      }
    }
  }
  if (e.startCentroidError) {
    const double start =
        std::hypot(firstRowValue(out / "trace.csv", "error_xg"), firstRowValue(out / "trace.csv", "error_yg"));
    std::cout << "  start centroid error " << start << " m\n";
    EXPECT_GE(start, e.startCentroidError->first);
    EXPECT_LE(start, e.startCentroidError->second);
  }
  if (!HasFailure() && !previous) fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ScenarioRun, ::testing::ValuesIn(shippedScenarioExpectations()),
                         [](const auto& info) {  // GoogleTest names: letters, digits and '_' (1e-5 -> 1e_5)
                           std::string name = info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(ShippedScenarios, EveryFileHasExpectationsAndEveryExpectationAFile) {
  std::set<std::string> files, expected;
  for (const auto& entry : fs::directory_iterator(scenarioDir))
    if (entry.path().extension() == ".yaml") files.insert(entry.path().stem().string());
  for (const auto& e : shippedScenarioExpectations())
    EXPECT_TRUE(expected.insert(e.name).second) << "twice: " << e.name;
  for (const auto& f : files)
    EXPECT_TRUE(expected.count(f)) << f << ".yaml has no expectation in scenario_expectations.cpp";
  for (const auto& e : expected) EXPECT_TRUE(files.count(e)) << e << ": no such file in bringup/scenarios";
}

}  // namespace
