// sensor_msgs/Image (imaging -> segmentation): decoded as the runtime does; the frame sequence of
// its frame_id, its stamp's age, and the segmentation's size checks before it wraps the bytes.
#include "cdr_harness.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sensor_msgs::msg::dds_::Image_>(data, size, [](const auto& image) {
    volatile bool seq = sonoservo::graph::parseFrameSequence(image.header().frame_id()).has_value();
    volatile double age = sonoservo::graph::ageOf(image.header().stamp());
    (void)seq;
    (void)age;
    // What segmentation requires before it reads the pixels (segmentation_component.cpp).
    if (image.width() == 0 || image.height() == 0 || image.step() < image.width()) return;
    if (image.data().size() != static_cast<std::size_t>(image.step()) * image.height()) return;
    volatile std::uint8_t last =
        image.data()[static_cast<std::size_t>(image.step()) * (image.height() - 1) + image.width() - 1];
    (void)last;
  });
}
