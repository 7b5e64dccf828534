#include "sonoservo/pipeline/settings_from_config.hpp"

namespace sonoservo::pipeline {

ServoSettings servoSettings(const config::Scenario& scenario) {
  ServoSettings s;
  s.features = scenario.servo.featureSet();
  s.law = scenario.servo.control.law;
  s.interaction = scenario.servo.control.interaction;
  s.tolerance = scenario.servo.control.tolerance;
  s.max_iterations = scenario.servo.control.max_iterations;
  s.run_to_horizon = scenario.servo.control.run_to_horizon;
  s.excitation_frames = scenario.servo.excitation.iterations;
  s.excitation_velocity = scenario.servo.excitation.velocity;
  for (const auto& t : scenario.targets) s.hold_frames.push_back(t.hold_iterations);
  s.target_count = static_cast<int>(scenario.targets.size());
  s.period = scenario.servo.control.period;
  s.stall_frames = scenario.servo.control.stall_frames;
  s.stall_ratio = scenario.servo.control.stall_ratio;
  s.compensation = scenario.servo.compensation;
  return s;
}

}  // namespace sonoservo::pipeline
