// geometry_msgs/WrenchStamped (robot -> mission, recorder): the force/torque sample through the
// graph conversion and the mission's finiteness check, the stamp's age.
#include "cdr_harness.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<geometry_msgs::msg::dds_::WrenchStamped_>(data, size, [](const auto& m) {
    const sonoservo::Vector6d wrench = sonoservo::graph::fromWrenchMsg(m.wrench());
    volatile bool finite = wrench.allFinite();
    volatile double magnitude = wrench.head<3>().norm();
    volatile double age = sonoservo::graph::ageOf(m.header().stamp());
    (void)finite;
    (void)magnitude;
    (void)age;
  });
}
