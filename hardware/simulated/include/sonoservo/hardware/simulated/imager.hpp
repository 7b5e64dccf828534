#pragma once
// The world side of a simulated probe: the image a probe of known geometry would take at a pose.
// Deterministic: the frame index seeds per-frame noise, so a run is reproducible. The simulator
// images through this directly (it knows the pose); the graph wraps it in a SimulatedProbe.
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::hardware::simulated {

class Imager {
 public:
  virtual ~Imager() = default;
  /// Size, pixel spacing and origin of the images (METHOD 1.1).
  virtual ImageGeometry geometry() const = 0;
  /// One CV_8UC1 image of geometry() size taken at world_T_probe.
  virtual cv::Mat image(const Pose& world_T_probe, std::uint64_t frame_index) = 0;
  /// "binary", "bmode", "volume".
  virtual std::string name() const = 0;
};

}  // namespace sonoservo::hardware::simulated
