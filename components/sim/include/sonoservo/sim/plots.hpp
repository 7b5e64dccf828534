#pragma once
// PNG figures of a run, like the thesis figures, drawn with PLplot (pngcairo device).
#include <filesystem>
#include <vector>

#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {

/// Writes feature_errors.png, velocities.png, trajectory.png, contours.png and, for model-free
/// runs, normal_errors.png into `dir`. Returns the files written.
std::vector<std::filesystem::path> writePlots(const SimulationResult& result, const std::filesystem::path& dir);

}  // namespace sonoservo::sim
