#pragma once
// The files `sonoservo sim` writes: summary.json, trace.csv (formats in docs/formats.md).
#include <filesystem>
#include <string>

#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {

std::string summaryJson(const SimulationResult& result);
void writeSummary(const SimulationResult& result, const std::filesystem::path& file);
void writeTrace(const SimulationResult& result, const std::filesystem::path& file);

}  // namespace sonoservo::sim
