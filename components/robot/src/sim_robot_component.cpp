// `sim_robot`: the robot component over the simulated robot, configured from parameters and, read
// at configure, the scenario's world: probe.start_pose, the body (contact:) and its force sensor
// (force_sensor:), the hand-eye transform and its error (hand_eye:), and the force loop (force:).
#include <sonoservo/runtime/component_registry.hpp>

#include <cmath>
#include <filesystem>

#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/hardware/simulated/simulated_robot.hpp"
#include "sonoservo/robot/robot_driver_component.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::robot {

struct SimRobotParameters {
  RobotComponentSettings settings;
  hardware::simulated::SimulatedRobotOptions robot;
  std::string scenario;            ///< the world read at configure (empty: none)
  std::optional<Pose> start_pose;  ///< given: replaces the scenario's
  bool flange_given = false;       ///< parameter flange_T_probe set (then the scenario may not set hand_eye)
};

namespace {

config::Scenario scenarioFile(const std::string& component, const std::string& path) {
  const std::string where = "component '" + component + "': parameter 'scenario': ";
  if (!std::filesystem::exists(path)) throw runtime::ParameterError(where + "no such file '" + path + "'");
  try {
    return config::loadScenarioFile(path);
  } catch (const std::exception& e) {
    throw runtime::ParameterError(where + "'" + path + "': " + e.what());
  }
}

bool isIdentity(const Pose& pose) { return pose.toVector() == Vector6d::Zero(); }

SimRobotParameters declareParameters(const runtime::ComponentOptions& options) {
  auto& p = options.parameters;
  const auto positive = runtime::check::positive<double>();
  SimRobotParameters out;
  const std::string scenario = p.declare<std::string>("scenario", "");
  const auto pose_parameter = [&](const char* key) -> std::optional<Pose> {
    const std::vector<double> v =
        p.declare<std::vector<double>>(key, {}, [](const std::vector<double>& v) -> std::optional<std::string> {
          if (v.empty() || v.size() == 6) return std::nullopt;
          return "expected [x, y, z, tux, tuy, tuz] (m, rad)";
        });
    if (v.empty()) return std::nullopt;
    for (double x : v)
      if (!std::isfinite(x))
        throw runtime::ParameterError("component '" + options.name + "': parameter '" + key + "': must be finite");
    return Pose::fromVector(Vector6d(Eigen::Map<const Vector6d>(v.data())));
  };
  out.start_pose = pose_parameter("start_pose");
  if (const std::optional<Pose> hand_eye = pose_parameter("flange_T_probe")) {
    out.robot.flange_T_probe = *hand_eye;
    out.flange_given = true;
  }
  if (out.start_pose) out.robot.start_pose = *out.start_pose;
  out.scenario = scenario;
  out.settings.command_rate = p.declare<double>("command_rate", 500.0, runtime::check::inRange(1.0, 10000.0));
  out.settings.state_rate = p.declare<double>("state_rate", 500.0, runtime::check::inRange(1.0, 10000.0));
  out.settings.command_timeout = p.declare<double>("command_timeout", out.settings.command_timeout, positive);
  out.robot.max_linear_velocity = p.declare<double>("max_linear_velocity", out.robot.max_linear_velocity, positive);
  out.robot.max_angular_velocity = p.declare<double>("max_angular_velocity", out.robot.max_angular_velocity, positive);
  out.robot.max_linear_acceleration =
      p.declare<double>("max_linear_acceleration", out.robot.max_linear_acceleration, positive);
  out.robot.max_angular_acceleration =
      p.declare<double>("max_angular_acceleration", out.robot.max_angular_acceleration, positive);
  try {
    out.robot.validate();
  } catch (const std::invalid_argument& e) {
    throw runtime::ParameterError("component '" + options.name + "': " + e.what());
  }
  return out;
}

}  // namespace

SimRobotComponent::SimRobotComponent(const runtime::ComponentOptions& options)
    : SimRobotComponent(options, declareParameters(options)) {}

SimRobotComponent::SimRobotComponent(const runtime::ComponentOptions& options, const SimRobotParameters& p)
    : RobotDriverComponent(options, {p.settings, std::make_unique<hardware::simulated::SimulatedRobot>(p.robot)}),
      robot_(&dynamic_cast<hardware::simulated::SimulatedRobot&>(driver())),
      scenario_path_(p.scenario),
      start_pose_given_(p.start_pose.has_value()),
      flange_given_(p.flange_given),
      true_pose_(context().createPublisher<geometry_msgs::msg::dds_::PoseStamped_>(
          "sim/probe_pose", runtime::qos::robotState(), runtime::PublishWhen::Always)) {}

void SimRobotComponent::afterCycle(const builtin_interfaces::msg::dds_::Time_& stamp) {
  if (!robot_->options().flange_T_probe_estimate) return;
  geometry_msgs::msg::dds_::PoseStamped_ pose;
  pose.header().stamp(stamp);
  pose.header().frame_id("world");
  pose.pose(graph::toPoseMsg(robot_->truePose()));
  true_pose_.publish(pose);
}

// The world of the scenario: where the probe starts, the body it touches and the sensor that
// measures it, the true hand-eye transform and the controller's estimate of it, the force loop.
void SimRobotComponent::onConfigure() {
  if (!scenario_path_.empty()) {
    hardware::simulated::SimulatedRobot& robot = *robot_;
    const config::Scenario s = scenarioFile(name(), scenario_path_);  // a ParameterError naming the file
    const bool hand_eye = !isIdentity(s.world.flange_T_probe) || !isIdentity(s.servo.flange_T_probe);
    if (hand_eye && flange_given_)
      throw runtime::ParameterError("component '" + name() +
                                    "': parameter 'flange_T_probe' and the scenario's hand_eye: both set");
    try {
      if (!start_pose_given_) robot.setStartPose(s.world.start_pose);
      const Pose flange = hand_eye ? s.world.flange_T_probe : robot.options().flange_T_probe;
      robot.setWorld(s.world.contact, s.world.force_sensor, flange,
                     hand_eye ? std::optional<Pose>(s.servo.flange_T_probe) : std::nullopt);
      loop().setForceControl(s.servo.force);
    } catch (const std::invalid_argument& e) {
      throw runtime::ParameterError("component '" + name() + "': parameter 'scenario': " + e.what());
    }
  }
  RobotDriverComponent::onConfigure();
}

}  // namespace sonoservo::robot

SONOSERVO_REGISTER_COMPONENT(sonoservo::robot::SimRobotComponent, "sim_robot")
