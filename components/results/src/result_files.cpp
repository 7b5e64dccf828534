#include "sonoservo/results/result_files.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace sonoservo::results {
namespace {

nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json vectorJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(finiteOrNull(v[i]));
  return a;
}

nlohmann::json targetJson(const TargetResult& t) {
  nlohmann::json j;
  j["converged"] = t.converged;
  j["iterations"] = t.iterations;
  j["time"] = t.time;
  j["feature_error"] = vectorJson(t.feature_error);
  j["feature_error_norm"] = finiteOrNull(t.feature_error_norm);
  j["position_error"] = t.position_error;
  j["rotation_error"] = t.rotation_error;
  if (t.constrained_dofs >= 0) j["constrained_dofs"] = t.constrained_dofs;
  j["target_pose"] = vectorJson(t.target_pose.toVector());
  j["reached_pose"] = vectorJson(t.reached_pose.toVector());
  j["desired_features"] = vectorJson(t.desired_features);
  if (t.exact_desired_features.size() > 0) j["exact_desired_features"] = vectorJson(t.exact_desired_features);
  if (!t.fault.empty()) j["fault"] = t.fault;
  if (std::isfinite(t.final_normal_error_mean_deg)) {
    j["normal_error_mean_deg"] = t.final_normal_error_mean_deg;
    j["normal_error_max_deg"] = t.final_normal_error_max_deg;
  }
  if (std::isfinite(t.max_force)) j["max_force"] = t.max_force;
  if (std::isfinite(t.force_mean)) j["force_mean"] = t.force_mean;
  if (std::isfinite(t.force_rms_error)) j["force_rms_error"] = t.force_rms_error;
  if (t.tracking_frames > 0) {
    j["tracking_error_rms"] = finiteOrNull(t.tracking_error_rms);
    j["tracking_pose_error_rms"] = {{"position", finiteOrNull(t.tracking_position_error_rms)},
                                    {"rotation", finiteOrNull(t.tracking_rotation_error_rms)}};
    j["tracking_frames"] = t.tracking_frames;
  }
  return j;
}

std::ofstream openForWriting(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out << std::setprecision(17);
  return out;
}

}  // namespace

std::string summaryJson(const RunResult& result) {
  nlohmann::json j;
  j["ok"] = result.ok;
  j["features"] = result.labels;
  j["targets"] = nlohmann::json::array();
  for (const auto& t : result.targets) j["targets"].push_back(targetJson(t));
  if (!result.error.empty()) j["error"] = result.error;
  if (std::isfinite(result.max_force)) j["max_force"] = result.max_force;
  if (result.force) j["force_desired"] = result.force->desired;
  return j.dump(2);
}

void writeSummary(const RunResult& result, const std::filesystem::path& file) {
  openForWriting(file) << summaryJson(result) << "\n";
}

void writeTrace(const RunResult& result, const std::filesystem::path& file) {
  std::ofstream out = openForWriting(file);
  out << "time,target,phase,iteration";
  for (const char* prefix : {"s_", "s_star_", "error_"})
    for (const auto& label : result.labels) out << "," << prefix << label;
  out << ",vx,vy,vz,wx,wy,wz,x,y,z,tux,tuy,tuz,normal_error_mean_deg,normal_error_max_deg";
  const bool wrench = result.hasWrench();  // contact runs only: other runs' files stay as they were
  if (wrench) out << ",fx,fy,fz,tx,ty,tz";
  const bool object = result.hasObjectMotion();  // moving objects only
  if (object) out << ",object_x,object_y,object_z,object_tux,object_tuy,object_tuz";
  out << ",status\n";
  const std::size_t k = result.labels.size();
  auto put = [&](const Eigen::VectorXd& v) {
    for (std::size_t i = 0; i < k; ++i) {
      out << ",";
      if (static_cast<std::size_t>(v.size()) == k && std::isfinite(v[i])) out << v[i];
    }
  };
  auto putNumber = [&](double v) {
    out << ",";
    if (std::isfinite(v)) out << v;
  };
  for (const auto& r : result.trace) {
    out << r.time << "," << r.target << "," << toString(r.phase) << "," << r.iteration;
    put(r.s);
    put(r.s_star);
    put(r.error);
    for (int i = 0; i < 6; ++i) out << "," << r.velocity[i];
    for (int i = 0; i < 6; ++i) out << "," << r.pose[i];
    putNumber(r.normal_error_mean_deg);
    putNumber(r.normal_error_max_deg);
    if (wrench)
      for (int i = 0; i < 6; ++i) putNumber(r.wrench ? (*r.wrench)[i] : std::nan(""));
    if (object)
      for (int i = 0; i < 6; ++i) putNumber(r.object ? (*r.object)[i] : std::nan(""));
    std::string status = r.status;
    for (char& c : status)
      if (c == ',' || c == '\n') c = ';';
    out << "," << status << "\n";
  }
}

}  // namespace sonoservo::results
