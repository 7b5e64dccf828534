#pragma once
// The per-target lines `sonoservo sim` and `sonoservo launch` print after a run.
#include <filesystem>
#include <string>

#include "sonoservo/results/run_result.hpp"

namespace sonoservo::cli {

/// One line per target (reached or not, iterations, |s - s*|, pose error, fault) and where the
/// result files are; a run that could not start is reported on stderr as "<command>: <error>".
void printRunReport(const results::RunResult& result, const std::filesystem::path& out, const std::string& command);

}  // namespace sonoservo::cli
