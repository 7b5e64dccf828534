// sonoservo_msgs/ServoFeatures (servo -> mission, recorder): the rows x cols interaction matrix
// against its data, as a reader of it must check before indexing.
#include "cdr_harness.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::ServoFeatures_>(data, size, [](const auto& m) {
    volatile double age = sonoservo::graph::ageOf(m.header().stamp());
    (void)age;
    const std::uint64_t cells = static_cast<std::uint64_t>(m.rows()) * m.cols();
    if (cells != m.interaction_matrix().size()) return;
    if (cells > 0) {
      volatile double last = m.interaction_matrix()[cells - 1];
      (void)last;
    }
  });
}
