// geometry_msgs/TwistStamped (servo -> command streamer -> robot): fromTwistMsg and the stamp's
// age, the two checks of the robot driver's onCommand.
#include "cdr_harness.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<geometry_msgs::msg::dds_::TwistStamped_>(data, size, [](const auto& msg) {
    const sonoservo::Twist twist = sonoservo::graph::fromTwistMsg(msg.twist());
    volatile bool finite = twist.allFinite();
    volatile double age = sonoservo::graph::ageOf(msg.header().stamp());
    (void)finite;
    (void)age;
  });
}
