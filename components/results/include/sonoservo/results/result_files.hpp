#pragma once
// The files a run writes (`sonoservo sim`, `sonoservo launch`): summary.json, trace.csv (formats in docs/formats.md).
#include <filesystem>
#include <string>

#include "sonoservo/results/run_result.hpp"

namespace sonoservo::results {

std::string summaryJson(const RunResult& result);
void writeSummary(const RunResult& result, const std::filesystem::path& file);
void writeTrace(const RunResult& result, const std::filesystem::path& file);

}  // namespace sonoservo::results
