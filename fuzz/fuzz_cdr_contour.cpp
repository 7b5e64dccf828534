// sonoservo_msgs/Contour (segmentation -> estimation): points to the core contour, validated and
// oriented as the estimation component does, then its features.
#include "cdr_harness.hpp"
#include "sonoservo/core/features.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::Contour_>(data, size, [](const auto& msg) {
    volatile bool seq = sonoservo::graph::sameStamp(msg.header().stamp(), msg.header().stamp());
    (void)seq;
    sonoservo::Contour contour;
    contour.points = sonoservo::graph::fromPointMsgs(msg.points());
    if (!(msg.quality() > 0)) return;
    sonoservo::validateContour(contour);
    contour = sonoservo::counterClockwise(std::move(contour));
    volatile double area = sonoservo::computeSectionFeatures(contour).moments.area();
    (void)area;
  });
}
