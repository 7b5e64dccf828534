// sonoservo_msgs/ImageGeometry (probe/geometry -> segmentation): the component's conversion to the
// core ImageGeometry and its validate().
#include "cdr_harness.hpp"
#include "sonoservo/core/image_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::ImageGeometry_>(data, size, [](const auto& m) {
    sonoservo::ImageGeometry g;  // as SegmentationComponent::onGeometry
    g.width_px = static_cast<int>(m.width_px());
    g.height_px = static_cast<int>(m.height_px());
    g.spacing_x = m.spacing_x();
    g.spacing_y = m.spacing_y();
    g.origin = {m.origin_x(), m.origin_y()};
    g.validate();
  });
}
