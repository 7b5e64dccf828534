#include <sonoservo/campaign/campaign_run.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "campaign_plot.hpp"
#include "sonoservo/config/config_error.hpp"
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::campaign {

namespace {

constexpr const char* kHeader =
    "index,seed,offset_position,offset_rotation,contour_std,success,converged,pose_checked,iterations,"
    "feature_error,position_error,rotation_error,fault";

/// What identifies the runs of a campaign: a runs.csv is resumed only by the campaign that wrote it.
std::string identity(const CampaignSpec& s) {
  std::ostringstream id;
  id.precision(17);
  id << "# campaign " << std::filesystem::path(s.scenario).filename().string() << " seed " << s.seed << " around "
     << (s.around == CampaignSpec::Around::Target ? "target" : "start") << " position " << s.position << " rotation "
     << s.rotation << " noise " << (s.contourStd ? s.contourStd->first : -1) << " "
     << (s.contourStd ? s.contourStd->second : -1) << " success " << s.successPosition << " " << s.successRotation;
  return id.str();
}

Pose reference(const CampaignSpec& spec) {
  const config::Scenario scenario = config::loadScenarioFile(spec.scenario);
  if (spec.around == CampaignSpec::Around::Start) return scenario.world.start_pose;
  if (scenario.targets.empty()) throw config::ConfigError("scenario '" + spec.scenario + "' has no target");
  return scenario.targets.front().pose;
}

std::string csvRow(const RunOutcome& r) {
  std::ostringstream row;
  row.precision(9);
  std::string fault = r.fault;
  for (char& c : fault)
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  row << r.index << ',' << r.seed << ',' << r.offsetPosition << ',' << r.offsetRotation << ',' << r.contourStd << ','
      << r.success << ',' << r.converged << ',' << r.poseChecked << ',' << r.iterations << ',' << r.featureError << ','
      << r.positionError << ',' << r.rotationError << ',' << fault;
  return row.str();
}

RunOutcome parseRow(const std::string& line) {
  std::vector<std::string> c;
  std::stringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
  if (c.size() == 12) c.emplace_back();  // empty fault
  if (c.size() != 13) throw config::ConfigError("runs.csv: a row of " + std::to_string(c.size()) + " columns");
  RunOutcome r;
  try {
    r.index = std::stoi(c[0]);
    r.seed = std::stoull(c[1]);
    r.offsetPosition = std::stod(c[2]);
    r.offsetRotation = std::stod(c[3]);
    r.contourStd = std::stod(c[4]);
    r.success = c[5] == "1";
    r.converged = c[6] == "1";
    r.poseChecked = c[7] == "1";
    r.iterations = std::stoi(c[8]);
    r.featureError = std::stod(c[9]);
    r.positionError = std::stod(c[10]);
    r.rotationError = std::stod(c[11]);
    r.fault = c[12];
  } catch (const std::exception&) {
    throw config::ConfigError("runs.csv: unreadable row '" + line + "'");
  }
  return r;
}

/// The runs an earlier, interrupted invocation of the same campaign finished.
std::map<int, RunOutcome> previousRuns(const CampaignSpec& spec, const std::filesystem::path& file) {
  std::map<int, RunOutcome> runs;
  std::ifstream in(file);
  if (!in) return runs;
  std::string line;
  if (!std::getline(in, line) || line != identity(spec))
    throw config::ConfigError(file.string() + " belongs to another campaign (" + line +
                              "); remove it or drop --resume");
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (!line.empty()) {
      const RunOutcome r = parseRow(line);
      if (r.index >= 0 && r.index < spec.runs) runs[r.index] = r;
    }
  return runs;
}

RunOutcome runOne(const CampaignSpec& spec, const Pose& ref, int index) {
  const DrawnStart start = drawStart(spec, ref, index);
  RunOutcome out;
  out.index = index;
  out.seed = start.seed;
  out.offsetPosition = start.offsetPosition;
  out.offsetRotation = start.offsetRotation;
  out.contourStd = start.contourStd;
  try {
    config::Scenario scenario = config::loadScenarioFile(spec.scenario);
    scenario.world.start_pose = start.pose;
    if (spec.contourStd) {
      scenario.world.noise.contour_std = start.contourStd;
      scenario.world.noise.seed = static_cast<unsigned long>(start.seed);
    }
    sim::Perception perception = sim::makeDefaultPerception(scenario);
    const results::RunResult r = sim::runScenario(scenario, perception);
    if (!r.error.empty() || r.targets.empty()) {
      out.fault = r.error.empty() ? "no target run" : r.error;
      return out;
    }
    out.converged = true;
    out.poseChecked = true;
    bool poseOk = true;
    for (const auto& t : r.targets) {
      out.iterations += t.iterations;
      out.converged = out.converged && t.converged;
      const bool sixDof = t.constrained_dofs == 6;
      out.poseChecked = out.poseChecked && sixDof;
      if (sixDof)
        poseOk = poseOk && t.position_error <= spec.successPosition && t.rotation_error <= spec.successRotation;
      if (out.fault.empty() && !t.fault.empty()) out.fault = t.fault;
    }
    const auto& last = r.targets.back();
    out.featureError = last.feature_error_norm;
    out.positionError = last.position_error;
    out.rotationError = last.rotation_error;
    out.success = out.converged && poseOk;
    if (!out.success && out.fault.empty())
      out.fault = out.converged ? "features reached at another pose" : "target not reached";
  } catch (const std::exception& e) {
    out.fault = std::string("run failed: ") + e.what();
  }
  return out;
}

}  // namespace

DrawnStart drawStart(const CampaignSpec& spec, const Pose& ref, int index) {
  std::seed_seq seq{static_cast<std::uint32_t>(spec.seed), static_cast<std::uint32_t>(spec.seed >> 32),
                    static_cast<std::uint32_t>(index)};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  DrawnStart d;
  const Eigen::Vector3d dp(spec.position * unit(rng), spec.position * unit(rng), spec.position * unit(rng));
  Eigen::Vector3d axis(gauss(rng), gauss(rng), gauss(rng));
  if (axis.norm() < 1e-12) axis = Eigen::Vector3d::UnitZ();
  axis.normalize();
  const double angle = spec.rotation * fraction(rng);
  d.pose.translation = ref.translation + dp;
  d.pose.rotation = rotationFromVector(axis * angle) * ref.rotation;
  d.offsetPosition = dp.norm();
  d.offsetRotation = angle;
  if (spec.contourStd)
    d.contourStd = spec.contourStd->first + (spec.contourStd->second - spec.contourStd->first) * fraction(rng);
  d.seed = rng();
  return d;
}

CampaignSummary summarize(const std::vector<RunOutcome>& runs) {
  CampaignSummary s;
  s.runs = static_cast<int>(runs.size());
  for (const auto& r : runs) {
    s.successes += r.success;
    s.converged += r.converged;
  }
  if (s.runs == 0) return s;
  const double n = s.runs, p = s.successes / n, z = 1.96;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  s.rate = p;
  s.low = std::max(0.0, centre - half);
  s.high = std::min(1.0, centre + half);
  return s;
}

std::vector<RunOutcome> runCampaign(const CampaignSpec& spec, const CampaignOptions& options,
                                    const std::function<void(int, int)>& progress, const std::atomic<bool>& stop) {
  spec.validate();
  if (options.jobs < 1 || options.jobs > 256) throw config::ConfigError("--jobs must be in [1, 256]");
  const Pose ref = reference(spec);
  std::filesystem::create_directories(options.out);
  const auto table = options.out / "runs.csv";
  std::map<int, RunOutcome> done = options.resume ? previousRuns(spec, table) : std::map<int, RunOutcome>{};
  {  // rewrite the table with what is kept: a resumed table never holds a half-written row
    std::ofstream out(table, std::ios::trunc);
    out << identity(spec) << "\n" << kHeader << "\n";
    for (const auto& [i, r] : done) out << csvRow(r) << "\n";
  }
  std::vector<int> todo;
  for (int i = 0; i < spec.runs; ++i)
    if (!done.contains(i)) todo.push_back(i);
  std::mutex mutex;
  std::ofstream append(table, std::ios::app);
  std::atomic<std::size_t> next{0};
  int finished = static_cast<int>(done.size());
  if (progress) progress(finished, spec.runs);
  auto worker = [&] {
    for (std::size_t k; !stop.load() && (k = next.fetch_add(1)) < todo.size();) {
      RunOutcome r = runOne(spec, ref, todo[k]);
      std::lock_guard lock(mutex);
      append << csvRow(r) << std::endl;  // flushed: an interrupted campaign keeps every finished run
      done[r.index] = std::move(r);
      ++finished;
      if (progress) progress(finished, spec.runs);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(todo.size(), 1))); ++j)
    threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  std::vector<RunOutcome> all;
  for (auto& [i, r] : done) all.push_back(r);
  const CampaignSummary s = summarize(all);
  std::map<std::string, int> faults;
  for (const auto& r : all)
    if (!r.success) ++faults[r.fault.substr(0, r.fault.find_first_of(":;,("))];  // the fault's kind
  nlohmann::json j{{"scenario", spec.scenario},
                   {"runs_requested", spec.runs},
                   {"runs", s.runs},
                   {"complete", s.runs == spec.runs},
                   {"successes", s.successes},
                   {"converged_in_features", s.converged},
                   {"success_rate", s.rate},
                   {"success_rate_95ci", {s.low, s.high}},
                   {"seed", spec.seed},
                   {"start",
                    {{"around", spec.around == CampaignSpec::Around::Target ? "target" : "start"},
                     {"position", spec.position},
                     {"rotation", spec.rotation}}},
                   {"success_thresholds", {{"position", spec.successPosition}, {"rotation", spec.successRotation}}},
                   {"failures", faults}};
  std::ofstream(options.out / "summary.json") << j.dump(2) << "\n";
  if (options.plots && !all.empty()) writeSuccessPlot(all, spec, options.out / "success_vs_offset.png");
  return all;
}

}  // namespace sonoservo::campaign
