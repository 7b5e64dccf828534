// The servo in contact with a body (scenario `contact:`, `force_sensor:`): the keys and their
// errors, a run whose frames carry the force sensor's samples, and the loss of acoustic coupling
// taking the loop to its safe state (the probe still, the target abandoned with the reason).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::sim {
namespace {

using config::scenarioFromYaml;

// B1's ellipsoid 45 mm under a skin at y = 0 (body at y > 0), the probe's face 3 mm in.
const char* kContact = R"(
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0.045, 0, 0, 0, 0]}
probe: {start_pose: [0.003, 0.003, 0.004, 0.08, -0.1, 0.02]}
targets: [{pose: [0, 0.002, 0, 0, 0.05, 0]}]
features: [xg, yg, alpha, sqrt_a, l1]
control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 1.0e-6}
contact:
  plane: {point: [0, 0, 0], normal: [0, -2, 0]}
  stiffness: 1000
  damping: 10
force_sensor: {force_noise: 0.0, torque_noise: 0.0, seed: 3}
)";

std::string contactErrorOf(const std::string& yaml) {
  try {
    scenarioFromYaml(YAML::Load(yaml));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(ContactScenario, KeysLoadAndBadOnesNameTheKey) {
  const config::Scenario s = scenarioFromYaml(YAML::Load(kContact));
  ASSERT_TRUE(s.world.contact.has_value());
  EXPECT_EQ(s.world.contact->normal, -Eigen::Vector3d::UnitY());  // normalised
  EXPECT_DOUBLE_EQ(s.world.contact->stiffness, 1000.0);
  EXPECT_DOUBLE_EQ(s.world.contact->damping, 10.0);
  EXPECT_DOUBLE_EQ(s.world.contact->face_width, 0.04);  // exact sections: the default face
  EXPECT_EQ(s.world.force_sensor.seed, 3u);
  EXPECT_DOUBLE_EQ(s.world.force_sensor.rate, 1000.0);
  EXPECT_NE(contactErrorOf(replaced(kContact, "normal: [0, -2, 0]", "normal: [0, 0, 0]")).find("contact.plane.normal"),
            std::string::npos);
  EXPECT_NE(contactErrorOf(replaced(kContact, "stiffness: 1000", "stiffness: -1")).find("contact.stiffness"),
            std::string::npos);
  EXPECT_NE(contactErrorOf(replaced(kContact, "stiffness: 1000", "stiffnes: 1000")).find("contact.stiffnes"),
            std::string::npos);
  EXPECT_NE(contactErrorOf(replaced(kContact, "damping: 10", "damping: .nan")).find("contact.damping"),
            std::string::npos);
  EXPECT_NE(contactErrorOf(replaced(kContact, "seed: 3", "force_range: 0")).find("force_sensor.force_range"),
            std::string::npos);
  EXPECT_NE(contactErrorOf(replaced(kContact, "point: [0, 0, 0]", "point: [0, 0]")).find("contact.plane.point"),
            std::string::npos);
  const std::string no_contact = replaced(kContact, "contact:", "contact_off:");
  EXPECT_NE(contactErrorOf(no_contact).find("contact_off"), std::string::npos);
  // A sensor measures a contact: no sensor without a body.
  const std::string sensor_only =
      std::string(kContact).substr(0, std::string(kContact).find("contact:")) + "force_sensor: {seed: 1}\n";
  EXPECT_NE(contactErrorOf(sensor_only).find("force_sensor: only with contact"), std::string::npos);
  // Imaged modes: the face spans the image unless told otherwise.
  const std::string binary = std::string(kContact) + "imaging: binary\nprobe_image: {width: 0.05, depth: 0.08}\n";
  EXPECT_DOUBLE_EQ(scenarioFromYaml(YAML::Load(binary)).world.contact->face_width, 0.05);
}

TEST(ContactScenario, FramesCarryTheSensorsSampleOfTheContact) {
  const config::Scenario s = scenarioFromYaml(YAML::Load(kContact));
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.ok) << r.error << (r.targets.empty() ? "" : r.targets[0].fault);
  ASSERT_TRUE(r.hasWrench());
  // Noise-free sensor, no bias: the first frame is the face 3 mm in at rest, tilted a little:
  // about k x 3 mm = 3 N, out of the body (-Y of the probe, nearly).
  const Vector6d first = *r.trace.front().wrench;
  EXPECT_NEAR(first.head<3>().norm(), 3.0, 0.05);
  EXPECT_LT(first[1], -2.9);
  double largest = 0;
  for (const auto& row : r.trace) {
    ASSERT_TRUE(row.wrench.has_value());
    EXPECT_LT((*row.wrench)[1], 0.0) << "t = " << row.time;  // in contact throughout: pushed out
    largest = std::max(largest, row.wrench->head<3>().norm());
  }
  EXPECT_DOUBLE_EQ(r.targets[0].max_force, largest);
  // The reached pose's depth sets the final force: k times the face's mean depth (flat: the centre's).
  const Pose reached = r.targets[0].reached_pose;
  const double depth = reached.translation.y();
  EXPECT_NEAR(r.trace.back().wrench->head<3>().norm(), 1000.0 * depth, 0.05 * 1000.0 * depth + 0.02);
}

TEST(ContactScenario, LiftingOffTheSkinLosesTheImageAndStopsTheProbe) {
  // The exact section of a pose 4 mm above the skin: the servo lifts the probe toward it, the face
  // leaves the skin (first where the section is, then all of it), the section is lost and the loop
  // holds the probe still until it gives up.
  const std::string lifted = replaced(kContact, "pose: [0, 0.002, 0, 0, 0.05, 0]", "pose: [0, -0.004, 0, 0, 0.05, 0]");
  const SimulationResult r = runScenario(scenarioFromYaml(YAML::Load(lifted)));
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.targets.size(), 1u) << r.error;
  EXPECT_FALSE(r.targets[0].converged);
  EXPECT_NE(r.targets[0].fault.find("no acoustic coupling"), std::string::npos) << r.targets[0].fault;
  std::size_t lost = 0;
  while (lost < r.trace.size() && r.trace[lost].status.find("no acoustic coupling") == std::string::npos) ++lost;
  ASSERT_LT(lost, r.trace.size());
  ASSERT_GT(lost, 0u);  // it started in contact
  EXPECT_LT((*r.trace[lost - 1].wrench)[1], 0.0);
  for (std::size_t k = lost; k < r.trace.size(); ++k) {
    const auto& row = r.trace[k];
    EXPECT_EQ(row.velocity, Twist::Zero()) << "t = " << row.time;   // at rest
    EXPECT_EQ(row.pose, r.trace[lost].pose) << "t = " << row.time;  // and stays where it lost the image
    if (k > lost) {
      EXPECT_EQ(*row.wrench, *r.trace[lost + 1].wrench) << "t = " << row.time;  // a still probe
    }
  }
  EXPECT_GE(r.trace.size() - lost, 25u);  // the fault limit of consecutive bad frames
}

TEST(ContactScenario, AStartAboveTheSkinSeesNothing) {
  const std::string above = replaced(kContact, "start_pose: [0.003, 0.003,", "start_pose: [0.003, -0.0005,");
  const SimulationResult r = runScenario(scenarioFromYaml(YAML::Load(above)));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no acoustic coupling"), std::string::npos) << r.error;
}

// Hybrid control (METHOD 10.4): the probe starts 2 mm above the skin, approaches along +Y until
// it presses 2 N, then vision drives five components and the force loop vy at 1 kHz.
std::string hybrid(const std::string& force_keys) {
  std::string s = replaced(kContact, "start_pose: [0.003, 0.003,", "start_pose: [0.003, -0.002,");
  s = replaced(s, "force_noise: 0.0, torque_noise: 0.0", "force_noise: 0.05, torque_noise: 0.002");
  // The force loop moves the depth by the sensor noise (0.05 N: ~1 um at 1000 N/m), which puts a floor
  // of a few um on yg: a tolerance above it.
  s = replaced(s, "tolerance: 1.0e-6", "tolerance: 1.0e-5");
  return s + "force: {" + force_keys + "}\n";
}

TEST(HybridControl, ApproachesThenHoldsTheForceWhileVisionReachesTheTarget) {
  const config::Scenario s = scenarioFromYaml(YAML::Load(hybrid("axis: y, desired: 2.0, gain: 0.01, max: 6.0")));
  ASSERT_TRUE(s.servo.force.has_value());
  EXPECT_EQ(s.servo.control.law.excluded_axis, 1);
  const SimulationResult r = runScenario(s);
  ASSERT_TRUE(r.ok) << r.error << (r.targets.empty() ? "" : r.targets[0].fault);
  ASSERT_TRUE(r.force.has_value());
  // Approach rows first, moving along +Y only, then the servo.
  ASSERT_EQ(r.trace.front().phase, Phase::Approach);
  EXPECT_EQ(r.trace.front().velocity, (Twist() << 0, 0.005, 0, 0, 0, 0).finished());
  std::size_t approach = 0;
  while (approach < r.trace.size() && r.trace[approach].phase == Phase::Approach) ++approach;
  // 2 mm of air, then 2 N at 1000 N/m: about 4 mm at 5 mm/s = 0.8 s = 20 frames.
  EXPECT_NEAR(static_cast<double>(approach), 20.0, 2.0);
  const TargetResult& t = r.targets[0];
  EXPECT_NEAR(t.force_mean, 2.0, 0.02);
  EXPECT_LE(t.force_rms_error, 0.1);
  EXPECT_LT(r.max_force, 6.0);
  // The force sets the depth: 2 N at 1000 N/m is 2 mm for a face pressed about flat.
  EXPECT_NEAR(t.reached_pose.translation.y(), 0.002, 0.0003);
}

TEST(HybridControl, AnOverforceRetractsAndRests) {
  // Damping 100 N s/m: a level face touching the skin at the approach's 50 mm/s is 5 N at once,
  // above max 4 N.
  std::string text = hybrid("desired: 2.0, max: 4.0, approach_speed: 0.05");
  text = replaced(text, "damping: 10", "damping: 100");
  text = replaced(text, "0.004, 0.08, -0.1, 0.02]", "0.004, 0, -0.1, 0]");
  const SimulationResult r = runScenario(scenarioFromYaml(YAML::Load(text)));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("above max"), std::string::npos) << r.error;
  ASSERT_GE(r.trace.size(), 2u);
  // It retracted along -Y within that frame (1 kHz steps) until released: the last row is at rest,
  // pressing nothing beyond the sensor's noise.
  EXPECT_EQ(r.trace.back().velocity, Twist::Zero());
  EXPECT_LT(r.trace.back().wrench->head<3>().norm(), 0.3);
  EXPECT_LT(Pose::fromVector(r.trace.back().pose).translation.y(), 0.0005);
  EXPECT_GE(r.max_force, 4.0);
}

TEST(HybridControl, ForceKeysAreChecked) {
  EXPECT_NE(contactErrorOf(hybrid("desired: 2.0, max: 1.0")).find("force.max"), std::string::npos);
  EXPECT_NE(contactErrorOf(hybrid("axis: w, desired: 2.0, max: 6.0")).find("force.axis"), std::string::npos);
  EXPECT_NE(contactErrorOf(hybrid("desired: 2.0")).find("force.max"), std::string::npos);
  EXPECT_NE(contactErrorOf(hybrid("desired: 2.0, max: 6.0, gain: 0")).find("force.gain"), std::string::npos);
  EXPECT_NE(contactErrorOf(hybrid("desired: 2.0, max: 6.0, priority: {above: 0.5, below: 1.0}")).find("force.priority"),
            std::string::npos);
  // Without a body there is nothing to press on.
  const std::string no_body =
      std::string(kContact).substr(0, std::string(kContact).find("contact:")) + "force: {desired: 2.0, max: 6.0}\n";
  EXPECT_NE(contactErrorOf(no_body).find("force: needs contact"), std::string::npos);
}

}  // namespace
}  // namespace sonoservo::sim
