#include "sonoservo/sim/servo_settings.hpp"

namespace sonoservo::sim {

pipeline::ServoSettings servoSettings(const Scenario& scenario) {
  pipeline::ServoSettings s;
  s.features = scenario.featureSet();
  s.law = scenario.control.law;
  s.tolerance = scenario.control.tolerance;
  s.max_iterations = scenario.control.max_iterations;
  s.run_to_horizon = scenario.control.run_to_horizon;
  s.excitation_frames = scenario.excitation.iterations;
  s.excitation_velocity = scenario.excitation.velocity;
  for (const auto& t : scenario.targets) s.hold_frames.push_back(t.hold_iterations);
  s.target_count = static_cast<int>(scenario.targets.size());
  return s;
}

}  // namespace sonoservo::sim
