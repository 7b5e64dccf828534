#include "sonoservo/hardware/robot_driver.hpp"

namespace sonoservo::hardware {

bool RobotDriver::setCommand(const Twist& body_twist) {
  if (!body_twist.allFinite()) return false;
  command_ = body_twist;
  return true;
}

}  // namespace sonoservo::hardware
