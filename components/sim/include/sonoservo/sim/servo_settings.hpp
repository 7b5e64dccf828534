#pragma once
// ServoSettings from a scenario file (components/sim format): the servo and the simulated loop read
// the same file, so they run the same features, gain, tolerance, excitation and holds.
#include "sonoservo/control/servo_state_machine.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::control {

ServoSettings servoSettingsFromScenario(const sim::Scenario& scenario);

}  // namespace sonoservo::control
