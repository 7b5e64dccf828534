// sonoservo_msgs/RobotState (robot -> mission, recorder): pose, twists and stamps through the
// graph conversions.
#include "cdr_harness.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::RobotState_>(data, size, [](const auto& m) {
    volatile double age = sonoservo::graph::secondsBetween(m.last_command_stamp(), m.header().stamp());
    (void)age;
    volatile bool finite = sonoservo::graph::fromTwistMsg(m.probe_twist()).allFinite() &&
                           sonoservo::graph::fromTwistMsg(m.commanded_twist()).allFinite();
    (void)finite;
    const sonoservo::Pose pose = sonoservo::graph::fromPoseMsg(m.probe_pose());
    if (!pose.allFinite()) std::abort();
  });
}
