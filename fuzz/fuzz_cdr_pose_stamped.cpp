// geometry_msgs/PoseStamped (robot/probe pose -> imaging, segmentation, estimation, mission):
// fromPoseMsg (finite, unit quaternion) and the stamp's age.
#include "cdr_harness.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<geometry_msgs::msg::dds_::PoseStamped_>(data, size, [](const auto& msg) {
    volatile double age = sonoservo::graph::ageOf(msg.header().stamp());
    (void)age;
    const sonoservo::Pose pose = sonoservo::graph::fromPoseMsg(msg.pose());
    if (!pose.allFinite()) std::abort();  // fromPoseMsg must refuse, not pass NaN on
  });
}
