// sonoservo_msgs/ServoStatus (servo -> mission): its stamp and fields as the mission reads them.
#include "cdr_harness.hpp"
#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::ServoStatus_>(data, size, [](const auto& m) {
    volatile double age = sonoservo::graph::ageOf(m.header().stamp());
    (void)age;
    // The state as a name: an out-of-range state must not index past the table.
    volatile std::size_t n =
        sonoservo::pipeline::toString(static_cast<sonoservo::pipeline::ServoState>(m.state())).size();
    (void)n;
  });
}
