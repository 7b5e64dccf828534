#include "run_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace sonoservo::cli {

namespace {

/// A feature set that fixes fewer than 6 DOF (five features; a symmetric section) leaves the pose
/// free along the rest: the distance to the capture pose is then not an error of the servo, and
/// the line says so instead of printing it as "pose error".
void printPoseDistance(const results::TargetResult& t, std::size_t feature_rows) {
  const int dofs =
      t.constrained_dofs >= 0 ? t.constrained_dofs : static_cast<int>(std::min<std::size_t>(feature_rows, 6));
  if (dofs >= 6) {
    std::cout << ", pose error " << t.position_error << " m / " << t.rotation_error << " rad";
    return;
  }
  std::cout << "; these features fix " << dofs << " of the 6 DOF, so the pose is free along the other " << 6 - dofs
            << " (distance to the capture pose " << t.position_error << " m / " << t.rotation_error
            << " rad, not an error)";
}

}  // namespace

void printRunReport(const results::RunResult& r, const std::filesystem::path& out, const std::string& command) {
  if (!r.error.empty()) std::cerr << command << ": " << r.error << "\n";
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const auto& t = r.targets[i];
    std::cout << "target " << i + 1 << ": " << (t.converged ? "reached" : "NOT reached") << " after " << t.iterations
              << " iterations (" << t.time << " s), ";
    if (std::isfinite(t.feature_error_norm))
      std::cout << "|s - s*| = " << std::setprecision(3) << t.feature_error_norm;
    else
      std::cout << "no frame measured";
    printPoseDistance(t, r.labels.size());
    if (!t.fault.empty()) std::cout << ", fault: " << t.fault;
    if (std::isfinite(t.force_mean))
      std::cout << "; force " << t.force_mean << " N (RMS error " << t.force_rms_error << " N)";
    if (std::isfinite(t.max_force)) std::cout << ", max force " << t.max_force << " N";
    std::cout << "\n";
  }
  std::cout << "results: " << (out / "summary.json").string() << ", " << (out / "trace.csv").string() << "\n";
}

}  // namespace sonoservo::cli
