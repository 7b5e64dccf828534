// `sim_robot`: the robot component over the simulated robot, configured from parameters (and the
// scenario's probe.start_pose, read at configure).
#include <sonoservo/runtime/component_registry.hpp>

#include <cmath>
#include <filesystem>

#include "sonoservo/hardware/simulated/simulated_robot.hpp"
#include "sonoservo/robot/robot_driver_component.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::robot {

struct SimRobotParameters {
  RobotComponentSettings settings;
  hardware::simulated::SimulatedRobotOptions robot;
  std::string scenario;  ///< where the start pose comes from at configure (empty: start_pose or identity)
};

namespace {

Pose startPoseFromScenario(const std::string& component, const std::string& path) {
  const std::string where = "component '" + component + "': parameter 'scenario': ";
  if (!std::filesystem::exists(path)) throw runtime::ParameterError(where + "no such file '" + path + "'");
  try {
    return config::loadScenarioFile(path).world.start_pose;
  } catch (const std::exception& e) {
    throw runtime::ParameterError(where + "'" + path + "': " + e.what());
  }
}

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
  const std::optional<Pose> start = pose_parameter("start_pose");
  if (const std::optional<Pose> hand_eye = pose_parameter("flange_T_probe")) out.robot.flange_T_probe = *hand_eye;
  if (start)
    out.robot.start_pose = *start;
  else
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
      scenario_path_(p.scenario) {}

void SimRobotComponent::onConfigure() {
  if (!scenario_path_.empty()) {
    auto& robot = dynamic_cast<hardware::simulated::SimulatedRobot&>(driver());
    const Pose start = startPoseFromScenario(name(), scenario_path_);  // a ParameterError naming the file
    try {
      robot.setStartPose(start);
    } catch (const std::invalid_argument& e) {
      throw runtime::ParameterError("component '" + name() + "': parameter 'scenario': " + e.what());
    }
  }
  RobotDriverComponent::onConfigure();
}

}  // namespace sonoservo::robot

SONOSERVO_REGISTER_COMPONENT(sonoservo::robot::SimRobotComponent, "sim_robot")
