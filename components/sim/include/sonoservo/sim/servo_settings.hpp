#pragma once
// The servo's settings from a scenario file: the simulated loop and the graph's servo read the same
// file, so they run the same features, gain, tolerance, excitation and holds.
#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::sim {

pipeline::ServoSettings servoSettings(const Scenario& scenario);

}  // namespace sonoservo::sim
