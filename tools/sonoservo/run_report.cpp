#include "run_report.hpp"

#include <iomanip>
#include <iostream>

namespace sonoservo::cli {

void printRunReport(const sim::SimulationResult& r, const std::filesystem::path& out, const std::string& command) {
  if (!r.error.empty()) std::cerr << command << ": " << r.error << "\n";
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const auto& t = r.targets[i];
    std::cout << "target " << i + 1 << ": " << (t.converged ? "reached" : "NOT reached") << " after " << t.iterations
              << " iterations (" << t.time << " s), |s - s*| = " << std::setprecision(3) << t.feature_error_norm
              << ", pose error " << t.position_error << " m / " << t.rotation_error << " rad";
    if (!t.fault.empty()) std::cout << ", fault: " << t.fault;
    std::cout << "\n";
  }
  std::cout << "results: " << (out / "summary.json").string() << ", " << (out / "trace.csv").string() << "\n";
}

}  // namespace sonoservo::cli
