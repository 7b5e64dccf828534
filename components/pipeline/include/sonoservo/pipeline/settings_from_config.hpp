#pragma once
// The servo state machine's settings from a scenario's servo configuration and targets: the
// simulated loop and the graph's servo read the same file, so they run the same features, gain,
// tolerance, excitation and holds.
#include "sonoservo/config/scenario.hpp"
#include "sonoservo/pipeline/servo_state_machine.hpp"

namespace sonoservo::pipeline {

ServoSettings servoSettings(const config::Scenario& scenario);

}  // namespace sonoservo::pipeline
