// The servo's DDS-free state machine and the command shaper: same iterations as the simulated loop,
// targets, excitation, holds, bad frames and fault counting; acceleration limits and ramp to zero.
#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/pipeline/command_shaper.hpp"
#include "sonoservo/pipeline/settings_from_config.hpp"
#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/pipeline/target_capture.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/pipeline/scenario_target.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

#ifndef SONOSERVO_SCENARIO_DIR
#error "SONOSERVO_SCENARIO_DIR must point to bringup/scenarios"
#endif

namespace sonoservo::pipeline {
namespace {

config::Scenario defaultScenario() {
  return config::loadScenarioFile(std::string(SONOSERVO_SCENARIO_DIR) + "/ellipsoid_model_l1.yaml");
}

ServoFrame frameAt(const config::Scenario& s, const Pose& pose, std::uint64_t sequence = 0) {
  phantom::SliceOptions options;
  options.points = s.servo.contour_points;
  auto sections = phantom::slice(s.world.phantom, pose, options);  // exact normals attached
  return ServoFrame{sequence, sections};
}

// A loop that cannot reduce the error (the probe never moves here: the same frame every time, as
// on a fold where the commands chatter) ends after stall_frames servo frames with a fault that says
// why, well before max_iterations; run_to_horizon and stall_frames 0 keep the old behaviour.
int framesUntilEnd(ServoSettings settings, std::string& reason) {
  const config::Scenario s = defaultScenario();
  settings.max_iterations = 900;
  ServoStateMachine machine(settings);
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  const ServoFrame frame = frameAt(s, s.world.start_pose);
  for (int k = 1; k <= 1000; ++k) {
    const ServoStep step = machine.onFrame(frame);
    if (step.end != TargetEnd::None) {
      reason = step.reason;
      EXPECT_EQ(step.command, Twist::Zero());
      return k;
    }
  }
  return -1;
}

TEST(ServoStateMachine, NoProgressEndsTheTargetWithAFaultThatSaysSo) {
  const ServoSettings defaults = pipeline::servoSettings(defaultScenario());
  ASSERT_EQ(defaults.stall_frames, 500);
  std::string reason;
  EXPECT_EQ(framesUntilEnd(defaults, reason), 501);  // the first frame sets the mark
  EXPECT_NE(reason.find("no progress"), std::string::npos) << reason;
  EXPECT_NE(reason.find("fold"), std::string::npos) << reason;
  ServoSettings off = defaults;
  off.stall_frames = 0;
  EXPECT_EQ(framesUntilEnd(off, reason), 900);  // max_iterations
  EXPECT_EQ(reason.find("no progress"), std::string::npos) << reason;
  ServoSettings horizon = defaults;
  horizon.run_to_horizon = true;
  EXPECT_EQ(framesUntilEnd(horizon, reason), 900);
}

TEST(ServoStateMachine, SlowButSteadyProgressIsNoStall) {
  // lambda = 0.05 /s at 25 Hz: 0.2 % per frame, 250 frames 39 %: above the 10 % the detector asks.
  config::Scenario s = defaultScenario();
  ServoSettings settings = pipeline::servoSettings(s);
  settings.law.gain = 0.05;
  settings.max_iterations = 400;
  ServoStateMachine machine(settings);
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  Pose pose = s.world.start_pose;
  for (int k = 0; k < 400; ++k) {
    const ServoStep step = machine.onFrame(frameAt(s, pose, k));
    ASSERT_EQ(step.reason.find("no progress"), std::string::npos) << step.reason;
    if (step.end != TargetEnd::None) break;
    pose = applyBodyTwist(pose, step.command, s.servo.control.period);
  }
}

TEST(ServoStateMachine, ReproducesTheSimulatedLoopFrameForFrame) {
  const config::Scenario s = defaultScenario();
  const results::RunResult reference = sim::runScenario(s);
  ASSERT_TRUE(reference.ok);

  ServoStateMachine machine(pipeline::servoSettings(s));
  const auto target = pipeline::captureScenarioTarget(s, 0, {}).desired;
  machine.setTarget({0, target.s_star, std::nullopt});
  Pose pose = s.world.start_pose;
  ServoStep step;
  int frames = 0;
  for (; frames < 2000; ++frames) {
    step = machine.onFrame(frameAt(s, pose, frames));
    if (step.state != ServoState::Servoing) break;
    pose = applyBodyTwist(pose, step.command, s.servo.control.period);
  }
  ASSERT_EQ(step.state, ServoState::Finished) << step.reason;
  EXPECT_EQ(step.iteration, reference.targets[0].iterations);
  EXPECT_LT(positionDistance(pose, reference.targets[0].reached_pose), 1e-12);
  EXPECT_LT(rotationDistance(pose, reference.targets[0].reached_pose), 1e-10);
  // The first frame's command equals the simulated loop's first command.
  ASSERT_FALSE(reference.trace.empty());
  ServoStateMachine again(pipeline::servoSettings(s));
  again.setTarget({0, target.s_star, std::nullopt});
  const ServoStep first = again.onFrame(frameAt(s, s.world.start_pose));
  EXPECT_LT((first.command - reference.trace.front().velocity).norm(), 1e-15);
  EXPECT_EQ(first.phase, ServoPhase::Servo);
}

// control.interaction (METHOD 6): the law inverts L(s), L(s*) or their mean; the trace keeps L(s).
TEST(ServoStateMachine, InteractionChoiceSelectsTheMatrixTheLawInverts) {
  const config::Scenario s = defaultScenario();
  const CapturedTarget target = pipeline::captureScenarioTarget(s, 0, {}).desired;
  const ServoFrame frame = frameAt(s, s.world.start_pose);
  const ControlLaw law(pipeline::servoSettings(s).law);
  Eigen::MatrixXd L, L_star;
  for (const InteractionChoice choice :
       {InteractionChoice::Current, InteractionChoice::Desired, InteractionChoice::Mean}) {
    ServoSettings settings = pipeline::servoSettings(s);
    settings.interaction = choice;
    ServoStateMachine machine(settings);
    machine.setTarget({0, target.s_star, std::nullopt, target.sections});
    const ServoStep step = machine.onFrame(frame);
    ASSERT_TRUE(step.has_features);
    if (choice == InteractionChoice::Current) {
      L = step.interaction;
      ServoStateMachine at_target(pipeline::servoSettings(s));
      at_target.setTarget({0, target.s_star, std::nullopt});
      L_star = at_target.onFrame(ServoFrame{0, target.sections}).interaction;
    }
    EXPECT_TRUE(step.interaction.isApprox(L));  // reported: always the frame's own L(s)
    const Eigen::MatrixXd inverted = choice == InteractionChoice::Current   ? L
                                     : choice == InteractionChoice::Desired ? L_star
                                                                            : Eigen::MatrixXd(0.5 * (L + L_star));
    EXPECT_TRUE(step.command.isApprox(law.compute(inverted, step.error).velocity, 1e-12)) << toString(choice);
  }
  EXPECT_FALSE(L.isApprox(L_star, 1e-3));  // the start is far from the target: the three differ
}

TEST(ServoStateMachine, InteractionAtTheTargetNeedsItsSectionsWithNormals) {
  const config::Scenario s = defaultScenario();
  ServoSettings settings = pipeline::servoSettings(s);
  settings.interaction = InteractionChoice::Mean;
  ServoStateMachine machine(settings);
  const CapturedTarget target = pipeline::captureScenarioTarget(s, 0, {}).desired;
  try {
    machine.setTarget({0, target.s_star, std::nullopt});
    ADD_FAILURE() << "a target without sections was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.interaction mean needs L at the target"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(machine.state(), ServoState::Idle);  // nothing started
}

TEST(ServoStateMachine, IdleWithoutTargetCommandsNothing) {
  const config::Scenario s = defaultScenario();
  ServoStateMachine machine(pipeline::servoSettings(s));
  const ServoStep step = machine.onFrame(frameAt(s, s.world.start_pose));
  EXPECT_EQ(step.state, ServoState::Idle);
  EXPECT_TRUE(step.command.isZero(0));
  EXPECT_TRUE(step.has_features);  // s is still reported
}

TEST(ServoStateMachine, BadFramesGiveZeroCommandAndAFaultThenResume) {
  const config::Scenario s = defaultScenario();
  ServoStateMachine machine(pipeline::servoSettings(s));
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  ServoFrame nan = frameAt(s, s.world.start_pose);
  nan.sections[0].points[10].x() = std::nan("");
  ServoStep step = machine.onFrame(nan);
  EXPECT_EQ(step.state, ServoState::Fault);
  EXPECT_TRUE(step.command.isZero(0));
  EXPECT_FALSE(step.reason.empty());

  ServoFrame crossed = frameAt(s, s.world.start_pose);
  std::swap(crossed.sections[0].points[5], crossed.sections[0].points[200]);
  step = machine.onFrame(crossed);
  EXPECT_EQ(step.state, ServoState::Fault);
  EXPECT_NE(step.reason.find("intersect"), std::string::npos) << step.reason;

  step = machine.onFrame(ServoFrame{3, {}});
  EXPECT_EQ(step.state, ServoState::Fault);
  EXPECT_NE(step.reason.find("section"), std::string::npos) << step.reason;

  step = machine.onFrame(frameAt(s, s.world.start_pose));
  EXPECT_EQ(step.state, ServoState::Servoing);
  EXPECT_GT(step.command.norm(), 0.0);
  EXPECT_TRUE(step.reason.empty());
}

TEST(ServoStateMachine, ConsecutiveFaultsAbandonTheTarget) {
  const config::Scenario s = defaultScenario();
  ServoSettings settings = pipeline::servoSettings(s);
  ServoStateMachine machine(settings);
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  ServoStep step;
  for (int k = 0; k < settings.max_consecutive_faults; ++k) {
    EXPECT_FALSE(step.reason.starts_with(kAbandonedPrefix)) << k;
    step = machine.onBadFrame("stale frame");
  }
  EXPECT_EQ(step.state, ServoState::Fault);
  EXPECT_TRUE(step.reason.starts_with(kAbandonedPrefix)) << step.reason;
  // Abandoned is sticky: a good frame does not restart servoing, a new target does.
  step = machine.onFrame(frameAt(s, s.world.start_pose));
  EXPECT_EQ(step.state, ServoState::Fault);
  EXPECT_TRUE(step.command.isZero(0));
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  EXPECT_EQ(machine.onFrame(frameAt(s, s.world.start_pose)).state, ServoState::Servoing);
}

TEST(ServoStateMachine, SilenceFaultsWithoutCountingThenResumesOrAbandons) {
  const config::Scenario s = defaultScenario();
  ServoSettings settings = pipeline::servoSettings(s);
  ServoStateMachine machine(settings);
  // Without a target, silence is nothing to report.
  EXPECT_EQ(machine.onSilence(10.0, 0.08, 5.0).state, ServoState::Idle);
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  ASSERT_EQ(machine.onFrame(frameAt(s, s.world.start_pose)).state, ServoState::Servoing);
  // Below the timeout: nothing changes.
  EXPECT_EQ(machine.onSilence(0.05, 0.08, 5.0).state, ServoState::Servoing);
  // Many silent ticks (more than max_consecutive_faults): a fault that names the silence, zero
  // command, but never abandoned before abandon_after.
  ServoStep step;
  for (int k = 0; k < 3 * settings.max_consecutive_faults; ++k) step = machine.onSilence(0.1 + 0.01 * k, 0.08, 5.0);
  EXPECT_EQ(step.state, ServoState::Fault);
  EXPECT_TRUE(step.command.isZero(0));
  EXPECT_NE(step.reason.find("no frames"), std::string::npos) << step.reason;
  EXPECT_FALSE(step.reason.starts_with(kAbandonedPrefix)) << step.reason;
  // The reason is the same on every tick (the status is published on change only).
  EXPECT_EQ(machine.onSilence(0.3, 0.08, 5.0).reason, machine.onSilence(2.0, 0.08, 5.0).reason);
  // Frames come back: servoing resumes on the next good frame.
  step = machine.onFrame(frameAt(s, s.world.start_pose));
  EXPECT_EQ(step.state, ServoState::Servoing);
  EXPECT_GT(step.command.norm(), 0.0);
  // A silence as long as abandon_after abandons the target, sticky until a new one.
  step = machine.onSilence(5.0, 0.08, 5.0);
  EXPECT_TRUE(step.reason.starts_with(kAbandonedPrefix)) << step.reason;
  EXPECT_FALSE(machine.targetInProgress());
  EXPECT_EQ(machine.onFrame(frameAt(s, s.world.start_pose)).state, ServoState::Fault);
}

TEST(ServoStateMachine, SilenceDuringTheExcitationKeepsItsFrameBudget) {
  config::Scenario s = defaultScenario();
  ServoSettings settings = pipeline::servoSettings(s);
  settings.excitation_frames = 3;
  settings.excitation_velocity << 0.001, 0, 0, 0, 0, 0;
  ServoStateMachine machine(settings);
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  EXPECT_EQ(machine.onFrame(frameAt(s, s.world.start_pose)).phase, ServoPhase::Excitation);
  EXPECT_EQ(machine.onSilence(1.0, 0.08, 5.0).state, ServoState::Fault);
  // Two more open-loop frames remain: no frame was lost to the silence.
  EXPECT_EQ(machine.onFrame(frameAt(s, s.world.start_pose)).phase, ServoPhase::Excitation);
  const ServoStep last = machine.onFrame(frameAt(s, s.world.start_pose));
  EXPECT_EQ(last.phase, ServoPhase::Excitation);
  EXPECT_TRUE(last.command.isApprox(settings.excitation_velocity));
  EXPECT_EQ(machine.onFrame(frameAt(s, s.world.start_pose)).phase, ServoPhase::Servo);
}

TEST(ServoStateMachine, ExcitationThenServoThenHoldThenNextTarget) {
  const config::Scenario s = defaultScenario();
  ServoSettings settings = pipeline::servoSettings(s);
  settings.excitation_frames = 3;
  settings.excitation_velocity << 0.001, 0, 0, 0, 0, 0.01;
  settings.hold_frames = {2};
  settings.target_count = 2;
  settings.tolerance = 1e-3;
  ServoStateMachine machine(settings);
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  Pose pose = s.world.start_pose;
  for (int k = 0; k < 3; ++k) {
    const ServoStep step = machine.onFrame(frameAt(s, pose));
    EXPECT_EQ(step.phase, ServoPhase::Excitation);
    EXPECT_EQ(step.command, settings.excitation_velocity);
    pose = applyBodyTwist(pose, step.command, s.servo.control.period);
  }
  ServoStep step;
  for (int k = 0; k < 1000; ++k) {
    step = machine.onFrame(frameAt(s, pose));
    if (step.state != ServoState::Servoing) break;
    EXPECT_EQ(step.phase, ServoPhase::Servo);
    pose = applyBodyTwist(pose, step.command, s.servo.control.period);
  }
  ASSERT_EQ(step.state, ServoState::Holding);
  EXPECT_LT(step.error_norm, 1e-3);
  const int iterations = step.iteration;
  EXPECT_GT(iterations, 10);
  step = machine.onFrame(frameAt(s, pose));
  EXPECT_EQ(step.state, ServoState::Holding);
  EXPECT_EQ(step.phase, ServoPhase::Hold);
  step = machine.onFrame(frameAt(s, pose));
  EXPECT_EQ(step.state, ServoState::Converged);  // target 0 of 2: not finished
  EXPECT_EQ(step.iteration, iterations);
  EXPECT_TRUE(step.command.isZero(0));
  EXPECT_EQ(machine.onFrame(frameAt(s, pose)).state, ServoState::Converged);
}

TEST(ServoStateMachine, MaxIterationsAbandonsWithoutApplyingTheLastCommand) {
  const config::Scenario s = defaultScenario();
  ServoSettings settings = pipeline::servoSettings(s);
  settings.max_iterations = 5;
  ServoStateMachine machine(settings);
  machine.setTarget({0, pipeline::captureScenarioTarget(s, 0, {}).desired.s_star, std::nullopt});
  ServoStep step;
  for (int k = 0; k < 5; ++k) step = machine.onFrame(frameAt(s, s.world.start_pose));
  EXPECT_EQ(step.state, ServoState::Fault);
  EXPECT_TRUE(step.reason.starts_with(kAbandonedPrefix)) << step.reason;
  EXPECT_TRUE(step.command.isZero(0));
}

TEST(ServoStateMachine, RejectsMalformedTargets) {
  const config::Scenario s = defaultScenario();
  ServoStateMachine machine(pipeline::servoSettings(s));
  EXPECT_THROW(machine.setTarget({0, Eigen::VectorXd::Zero(3), std::nullopt}), std::invalid_argument);
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(5);
  bad[2] = std::nan("");
  EXPECT_THROW(machine.setTarget({0, bad, std::nullopt}), std::invalid_argument);
  EXPECT_THROW(machine.setTarget({0, Eigen::VectorXd::Zero(5), -1.0}), std::invalid_argument);
  EXPECT_EQ(machine.state(), ServoState::Idle);
}

TEST(TargetCapture, AMissedPlaneIsAnError) {
  const config::Scenario s = defaultScenario();
  EXPECT_THROW(
      captureTarget(s.world.phantom, Pose::fromVector(Vector6d{0, 0, 0.5, 0, 0, 0}), s.servo.featureSet(), 100),
      std::exception);
}

TEST(CommandShaper, LimitsAccelerationAndReachesTheCommand) {
  CommandShaper shaper({.max_linear_acceleration = 1.0, .max_angular_acceleration = 10.0, .timeout = 0.1});
  Twist command;
  command << 0.01, 0, 0, 0, 0, 0.5;
  shaper.step(0.0);
  shaper.setCommand(command, 0.0);
  const Twist first = shaper.step(0.002);
  // Angular: 0.5 rad/s at 10 rad/s^2 needs 50 ms; linear would need 10 ms: the angular part limits,
  // one scale keeps the direction of the change.
  EXPECT_NEAR(first[5], 10.0 * 0.002, 1e-12);
  EXPECT_NEAR(first[0] / first[5], command[0] / command[5], 1e-12);
  Twist out = first;
  for (int k = 2; k <= 30; ++k) out = shaper.step(0.002 * k);
  EXPECT_LT((out - command).norm(), 1e-12);  // 60 ms > 50 ms
}

TEST(CommandShaper, RampsToZeroWhenCommandsStop) {
  CommandShaper shaper({.max_linear_acceleration = 1.0, .max_angular_acceleration = 10.0, .timeout = 0.1});
  Twist command;
  command << 0.02, 0, 0, 0, 0, 0;
  shaper.step(0.0);
  shaper.setCommand(command, 0.0);
  double t = 0;
  for (; t < 0.1; t += 0.002) shaper.step(t);
  EXPECT_NEAR(shaper.output()[0], 0.02, 1e-12);  // held while fresh
  EXPECT_FALSE(shaper.stale(0.099));
  EXPECT_TRUE(shaper.stale(0.1011));
  const Twist after = shaper.step(0.102);
  EXPECT_LT(after[0], 0.02);
  EXPECT_GE(after[0], 0.02 - 1.0 * 0.004 - 1e-9);  // 4 ms since the last step
  for (t = 0.104; t < 0.14; t += 0.002) shaper.step(t);
  EXPECT_TRUE(shaper.output().isZero(1e-15));  // 0.02 m/s at 1 m/s^2: 20 ms of ramp
}

TEST(CommandShaper, NonFiniteCommandsBecomeZero) {
  CommandShaper shaper({});
  Twist bad = Twist::Zero();
  bad[1] = std::nan("");
  shaper.setCommand(bad, 0.0);
  shaper.step(0.0);
  const Twist out = shaper.step(0.01);
  EXPECT_TRUE(out.allFinite());
  EXPECT_TRUE(out.isZero(0));
  EXPECT_EQ(shaper.rejectedCommands(), 1);
  EXPECT_THROW(CommandShaper({.max_linear_acceleration = 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::pipeline
