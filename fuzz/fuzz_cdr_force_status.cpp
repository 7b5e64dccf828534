// sonoservo_msgs/ForceStatus (robot -> mission): phase, force and the fault text the mission
// reports when the force loop gives up.
#include <cmath>

#include "cdr_harness.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::ForceStatus_>(data, size, [](const auto& m) {
    namespace c = sonoservo_msgs::msg::ForceStatus_Constants;
    const bool gave_up = (m.phase() == c::PHASE_RETRACT || m.phase() == c::PHASE_REST) && !m.fault().empty();
    volatile std::size_t reason = gave_up ? ("force loop: " + m.fault()).size() : 0;
    volatile bool finite = std::isfinite(m.force()) && std::isfinite(m.desired());
    volatile double age = sonoservo::graph::ageOf(m.header().stamp());
    (void)reason;
    (void)finite;
    (void)age;
  });
}
