// sonoservo_msgs/ServoStatus (servo -> mission): its stamp and fields as the mission reads them.
#include "cdr_harness.hpp"
#include "sonoservo/control/servo_state_machine.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::ServoStatus_>(data, size, [](const auto& m) {
    volatile double age = sonoservo::graph::ageOf(m.header().stamp());
    (void)age;
    // The state as a name: an out-of-range state must not index past the table.
    volatile std::size_t n =
        sonoservo::control::toString(static_cast<sonoservo::control::ServoState>(m.state())).size();
    (void)n;
  });
}
