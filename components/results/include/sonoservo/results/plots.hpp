#pragma once
// PNG figures of a run, like the thesis figures, drawn with PLplot (pngcairo device).
#include <filesystem>
#include <vector>

#include "sonoservo/results/run_result.hpp"

namespace sonoservo::results {

/// Writes feature_errors.png, velocities.png, trajectory.png, contours.png, for model-free runs
/// normal_errors.png and for runs in contact force.png into `dir`. Returns the files written.
std::vector<std::filesystem::path> writePlots(const RunResult& result, const std::filesystem::path& dir);

}  // namespace sonoservo::results
