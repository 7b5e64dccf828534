#pragma once
// The probe seen by the imaging component and the simulator: something that returns a mono8 image
// of known geometry for a probe pose. Real drivers and the simulated probes below share this, so the
// rest of the system never knows which probe it has.
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::hardware {

class ProbeDriver {
 public:
  virtual ~ProbeDriver() = default;
  /// Size, pixel spacing and origin of the images (METHOD 1.1).
  virtual ImageGeometry geometry() const = 0;
  /// One CV_8UC1 image of geometry() size taken at world_T_probe. frame_index identifies the frame
  /// (simulators use it to seed per-frame noise, so a run is reproducible).
  virtual cv::Mat acquire(const Pose& world_T_probe, std::uint64_t frame_index) = 0;
  virtual std::string name() const = 0;
};

}  // namespace sonoservo::hardware
