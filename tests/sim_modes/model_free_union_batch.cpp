// Diagnosis batch for six-feature model-free servoing on asymmetric unions (issue #3): random
// ellipsoid bodies with 1-2 lobes, random start / target poses a few mm and degrees apart, the
// thesis's open loop (0, -1, 1.2) mm/s x 100 frames, then two targets. Each case runs with model
// normals and with each requested estimator and is classified:
//   ok             every target reached, pose within 1e-5 m and 2e-3 rad
//   wrong_pose     the image converged but to another pose (six moments only locally unique)
//   fault_cond     the control law stopped on an ill-conditioned L
//   fault_other    another fault (lost section, estimator fault)
//   slow           max_iterations reached without the tolerance
//   setup          the case cannot start (target section lacks phi2, ...)
// Not a test: a tool to measure success rates. Usage:
//   model_free_union_batch [--cases N] [--seed S] [--methods model,curved_line,straight_line]
//                          [--write-yaml DIR] [--scenario FILE]... [--features xg,yg,...]
//                          [--interaction current|desired|mean] [--json FILE]
// With --cases 0 the --scenario files are diagnosed instead: --seed 0 prints, every 25 frames,
// the estimated normals more than 5 deg off, the relative error of each row of L and the smallest
// real part of eig(L_true L_est^-1) (METHOD 6 stability); --seed 1 the raw, row-scaled and
// equilibrated condition numbers of the exact L along the run; --seed 2 just runs and classifies.
// Six-feature runs also print, per target, the sign of det L (exact normals) at the servo start,
// at the target and at the reached pose: which sheet of the folded map pose -> s each lies on.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace {

using namespace sonoservo;

struct CaseOutcome {
  std::string label;
  double worst_position = 0, worst_rotation = 0, final_error = 0;
  int iterations = 0;
  std::string detail;
};

std::string vec(const std::vector<double>& v) {
  std::ostringstream o;
  o.precision(6);
  o << "[";
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  o << "]";
  return o.str();
}

// A random organ-sized asymmetric union: ellipsoid body and 1-2 lobes bulging out of its side.
std::string randomPhantom(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  std::ostringstream o;
  const double a = in(0.009, 0.014), b = in(0.015, 0.022), c = in(0.025, 0.035);
  // The body is tilted so that none of its symmetry planes is the image plane: an object
  // mirror-symmetric about a plane near the image plane shows the same section at two poses.
  o << "  shapes:\n    - {type: ellipsoid, semi_axes: " << vec({a, b, c})
    << ", pose: " << vec({0, 0, 0, in(0.2, 0.4) * (u(rng) < 0.5 ? -1 : 1), in(0.2, 0.4) * (u(rng) < 0.5 ? -1 : 1), 0})
    << "}\n";
  const int lobes = u(rng) < 0.5 ? 1 : 2;
  double previous_angle = -10;
  for (int k = 0; k < lobes; ++k) {
    double angle = in(0, 2 * M_PI);
    if (k == 1 && std::abs(std::remainder(angle - previous_angle, 2 * M_PI)) < 1.2)
      angle = previous_angle + M_PI * in(0.5, 1.2);
    previous_angle = angle;
    const double z =
        in(0.0005, 0.0025) * (u(rng) < 0.5 ? -1 : 1);  // off the image plane, still cut after the open loop
    const double fraction = in(0.7, 0.95);             // lobe centre inside the body, near its surface
    const double x = fraction * a * std::cos(angle), y = fraction * b * std::sin(angle);
    if (u(rng) < 0.5) {
      o << "    - {type: sphere, radius: " << in(0.006, 0.009) << ", pose: " << vec({x, y, z, 0, 0, 0}) << "}\n";
    } else {
      o << "    - {type: ellipsoid, semi_axes: " << vec({in(0.005, 0.008), in(0.004, 0.006), in(0.010, 0.015)})
        << ", pose: " << vec({x, y, z, in(-0.5, 0.5), in(-0.5, 0.5), in(-1.5, 1.5)}) << "}\n";
    }
  }
  return o.str();
}

std::vector<double> near(std::mt19937_64& rng, const std::vector<double>& base, double metres, double radians) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> out = base;
  for (int i = 0; i < 3; ++i) out[i] += metres * u(rng);
  for (int i = 3; i < 6; ++i) out[i] += radians * u(rng);
  return out;
}

/// --features a,b,... (the feature set of every generated case; default S6a with phi2).
std::string& featureList() {
  static std::string list = "xg, yg, alpha, sqrt_a, l1, phi2";
  return list;
}

/// --interaction current | desired | mean (control.interaction of every generated case).
std::string& interactionChoice() {
  static std::string choice = "current";
  return choice;
}

std::string randomScenario(std::mt19937_64& rng, const std::string& method) {
  std::ostringstream o;
  o << "description: random asymmetric union\nphantom:\n" << randomPhantom(rng);
  const auto target1 = near(rng, {0, 0, 0, 0, 0, 0}, 0.002, 0.08);
  const auto start = near(rng, target1, 0.002, 0.05);
  const auto target2 = near(rng, target1, 0.003, 0.08);
  o << "probe: {start_pose: " << vec(start) << "}\n";
  o << "targets:\n  - {pose: " << vec(target1) << "}\n  - {pose: " << vec(target2) << "}\n";
  o << "features: [" << featureList() << "]\nnormals: " << method << "\n";
  if (method == "curved_line") o << "estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 20}\n";
  if (method == "straight_line") o << "estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 10}\n";
  o << "excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}\n";
  o << "contour_points: 400\ncontrol: {gain: 0.2, period: 0.04, max_iterations: 3000, tolerance: 1.0e-7, interaction: "
    << interactionChoice() << "}\n";
  return o.str();
}

CaseOutcome classify(const results::RunResult& r) {
  CaseOutcome out;
  if (!r.error.empty()) return {"setup", 0, 0, 0, 0, r.error};
  for (const auto& t : r.targets) {
    out.worst_position = std::max(out.worst_position, t.position_error);
    out.worst_rotation = std::max(out.worst_rotation, t.rotation_error);
    out.final_error = std::max(out.final_error, t.feature_error_norm);
    out.iterations += t.iterations;
  }
  for (const auto& t : r.targets) {
    if (!t.fault.empty()) {
      out.label = t.fault.find("ill-conditioned") != std::string::npos ? "fault_cond" : "fault_other";
      out.detail = t.fault;
      return out;
    }
    if (!t.converged) {
      out.label = "slow";
      return out;
    }
  }
  out.label = out.worst_position <= 1e-5 && out.worst_rotation <= 2e-3 ? "ok" : "wrong_pose";
  return out;
}

// Sign of det L (exact normals) at a pose: the sheet of the map pose -> s it lies on. The loop
// cannot leave its sheet without crossing a fold (det L = 0, where the command blows up), so a
// target on the other sheet than the servo start is reached at another pose or not at all.
char determinantSign(const config::Scenario& s, const Pose& pose) {
  try {
    phantom::SliceOptions options;
    options.points = s.servo.contour_points;
    const auto sections = phantom::slice(s.world.phantom, pose, options);
    const double det = s.servo.featureSet().interaction({computeSectionFeatures(sections.front())}).determinant();
    return det > 0 ? '+' : det < 0 ? '-' : '0';
  } catch (const std::exception&) {
    return '?';
  }
}

// "det start/target/reached" per target, e.g. "-/+/-" when the loop began on the other sheet.
std::string sheets(const config::Scenario& s, const results::RunResult& r) {
  std::string out = "det start/target/reached";
  for (std::size_t k = 0; k < r.targets.size(); ++k) {
    const auto start = std::find_if(r.trace.begin(), r.trace.end(), [&](const results::TraceRow& row) {
      return row.target == static_cast<int>(k) && row.phase == results::Phase::Servo;
    });
    if (start == r.trace.end()) continue;
    out += std::string(" ") + determinantSign(s, Pose::fromVector(start->pose)) + "/" +
           determinantSign(s, r.targets[k].target_pose) + "/" + determinantSign(s, r.targets[k].reached_pose);
  }
  return out;
}

CaseOutcome runYaml(const std::string& text, const std::string& name) {
  try {
    const config::Scenario s = config::scenarioFromYaml(YAML::Load(text), name);
    if (s.servo.featureSet().rows() != 6) return classify(sim::runScenario(s));
    const results::RunResult r = sim::runScenario(s);
    CaseOutcome out = classify(r);
    if (r.error.empty()) out.detail = sheets(s, r) + (out.detail.empty() ? "" : "; " + out.detail);
    return out;
  } catch (const std::exception& e) {
    return {"setup", 0, 0, 0, 0, e.what()};
  }
}

// Condition numbers of the exact (model-normal) L along a finished run: raw, with unit rows,
// and with unit rows after expressing rotations in rad * 1 cm (to separate units from geometry).
double condition(const Eigen::MatrixXd& L) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(L);
  const auto& s = svd.singularValues();
  return s[0] / s[s.size() - 1];
}

// Wraps the estimator's provider and compares, every frame, L built from the estimated normals
// with L built from the exact normals at the same points: the relative row errors and the
// smallest real part of the eigenvalues of L_true L_est^-1 (the stability condition of METHOD 6).
class ComparingProvider : public sim::NormalProvider {
 public:
  ComparingProvider(std::unique_ptr<sim::NormalProvider> inner, const config::Scenario& s)
      : inner_(std::move(inner)), scenario_(s), set_(s.servo.featureSet()) {}
  std::vector<Contour> attach(const std::vector<Contour>& sections, const Pose& pose) override {
    auto out = inner_->attach(sections, pose);
    if (++frame_ % 25 == 0 && !out.empty()) {
      Contour exact{out[0].points, phantom::normalsAt(scenario_.world.phantom, pose, out[0].points)};
      const Eigen::MatrixXd Le = set_.interaction({computeSectionFeatures(out[0])});
      const Eigen::MatrixXd Lt = set_.interaction({computeSectionFeatures(exact)});
      std::printf("%5d", frame_);
      std::string bad;
      for (std::size_t k = 0; k < exact.points.size(); ++k) {
        const double c = std::abs(exact.normals[k].normalized().dot(out[0].normals[k].normalized()));
        const double deg = std::acos(std::min(1.0, c)) * 180 / M_PI;
        if (deg > 5) bad += " " + std::to_string(k) + ":" + std::to_string(static_cast<int>(deg));
      }
      std::printf(" bad[%s]", bad.c_str());
      for (int i = 0; i < Le.rows(); ++i) std::printf(" %.1e", (Le.row(i) - Lt.row(i)).norm() / Lt.row(i).norm());
      if (Le.rows() == 6) {
        const Eigen::VectorXcd ev = (Lt * Le.inverse()).eigenvalues();
        std::printf("  min Re eig %.3f", ev.real().minCoeff());
      }
      std::printf("\n");
    }
    return out;
  }
  bool warmingUp() const override { return inner_->warmingUp(); }
  std::string status() const override { return inner_->status(); }

 private:
  std::unique_ptr<sim::NormalProvider> inner_;
  const config::Scenario& scenario_;
  FeatureSet set_;
  int frame_ = 0;
};

void compareRows(const std::string& file) {
  const config::Scenario s = config::loadScenarioFile(file);
  sim::Perception p = sim::makeDefaultPerception(s);
  p.normals = std::make_unique<ComparingProvider>(std::move(p.normals), s);
  const results::RunResult r = sim::runScenario(s, p);
  for (const auto& t : r.targets)
    std::printf("target: converged %d |e| %.2e pos %.2e rot %.2e %s\n", t.converged, t.feature_error_norm,
                t.position_error, t.rotation_error, t.fault.c_str());
}

void diagnose(const std::string& file) {
  const config::Scenario s = config::loadScenarioFile(file);
  const results::RunResult r = sim::runScenario(s);
  const FeatureSet set = s.servo.featureSet();
  for (std::size_t k = 0; k < r.trace.size(); k += 50) {
    const auto& row = r.trace[k];
    phantom::SliceOptions options;
    options.points = s.servo.contour_points;
    const auto sections = phantom::slice(s.world.phantom, Pose::fromVector(row.pose), options);
    if (sections.empty()) continue;
    const SectionFeatures f = computeSectionFeatures(sections.front());
    Eigen::MatrixXd L = set.interaction({f});
    const double raw = condition(L);
    for (int i = 0; i < L.rows(); ++i) L.row(i).normalize();
    const double rows = condition(L);
    L.rightCols(3) /= 0.01;
    for (int i = 0; i < L.rows(); ++i) L.row(i).normalize();
    std::printf("%5zu %-10s phi2 %8.3f  cond raw %.2e  unit rows %.2e  rows+cols %.2e  %s\n", k,
                std::string(pipeline::toString(row.phase)).c_str(), f[Feature::Phi2], raw, rows, condition(L),
                row.status.substr(0, 40).c_str());
  }
}

void print(const std::string& name, const std::string& method, const CaseOutcome& c) {
  std::printf("%-28s %-14s %-12s pos %.2e m  rot %.2e rad  |e| %.1e  it %5d  %s\n", name.c_str(), method.c_str(),
              c.label.c_str(), c.worst_position, c.worst_rotation, c.final_error, c.iterations,
              c.detail.substr(0, 90).c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  estimation_sim::registerNormalSources();
  int cases = 10;
  unsigned long seed = 1;
  std::vector<std::string> methods = {"model", "curved_line", "straight_line"}, scenarios;
  std::string yaml_dir, json_file;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--cases")
      cases = std::stoi(value);
    else if (key == "--seed")
      seed = std::stoul(value);
    else if (key == "--write-yaml")
      yaml_dir = value;
    else if (key == "--json")
      json_file = value;
    else if (key == "--scenario")
      scenarios.push_back(value);
    else if (key == "--features")
      featureList() = value;
    else if (key == "--interaction")
      interactionChoice() = value;
    else if (key == "--methods") {
      methods.clear();
      std::stringstream list(value);
      for (std::string m; std::getline(list, m, ',');) methods.push_back(m);
    } else {
      std::cerr << "unknown option " << key << "\n";
      return 2;
    }
  }
  if (!scenarios.empty() && cases == 0) {
    if (seed <= 1) {  // --seed 0: estimated vs exact rows per frame; --seed 1: conditioning of the exact L
      for (const auto& file : scenarios) (seed == 0 ? compareRows : diagnose)(file);
      return 0;
    }
  }
  for (const auto& file : scenarios) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    print(file, "(file)", runYaml(text.str(), file));
  }
  std::map<std::string, std::map<std::string, int>> tally;
  for (int k = 0; k < cases; ++k) {
    for (const auto& method : methods) {
      std::mt19937_64 rng(seed * 1000003 + k);  // same object and poses for every method
      const std::string text = randomScenario(rng, method);
      const std::string name = "case_" + std::to_string(seed) + "_" + std::to_string(k);
      if (!yaml_dir.empty()) std::ofstream(yaml_dir + "/" + name + "_" + method + ".yaml") << text;
      const CaseOutcome c = runYaml(text, name);
      ++tally[method][c.label];
      print(name, method, c);
    }
  }
  for (const auto& [method, counts] : tally) {
    std::printf("%-14s", method.c_str());
    for (const auto& [label, n] : counts) std::printf("  %s %d/%d", label.c_str(), n, cases);
    std::printf("\n");
  }
  if (!json_file.empty())  // the tally, for bench/run-fold-study.sh
    std::ofstream(json_file) << nlohmann::json{{"seed", seed},
                                               {"cases", cases},
                                               {"features", featureList()},
                                               {"interaction", interactionChoice()},
                                               {"outcomes", tally}}
                                    .dump()
                             << "\n";
  return 0;
}
