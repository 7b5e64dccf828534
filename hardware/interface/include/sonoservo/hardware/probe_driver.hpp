#pragma once
// The ultrasound probe as the imaging component sees it: a device that hands out mono8 frames of
// known geometry, each with its acquisition stamp. It takes no pose: a real scanner does not know
// where the robot holds it (the pose comes from the robot, matched by stamp). Simulated probes
// (hardware/simulated) get their pose from an injected source and say which pose they imaged at.
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/hardware/device.hpp"

namespace sonoservo::hardware {

struct ProbeFrame {
  cv::Mat image;               ///< CV_8UC1 of geometry's size
  std::int64_t stamp_ns = 0;   ///< acquisition time, ns since the Unix epoch (system clock)
  std::uint64_t sequence = 0;  ///< the driver's frame counter (0, 1, ... since configure)
  ImageGeometry geometry;      ///< pixel -> probe-frame metres (METHOD 1.1)
  /// The pose the frame was taken at, when the driver knows it (simulated probes only).
  std::optional<Pose> world_T_probe;
};

/// What one acquire() gave: a frame, nothing yet (no new frame; a simulated probe without a
/// usable pose), or a failure of the device (the loop calls fail() or retries, its choice).
struct Acquisition {
  enum class Outcome { Frame, NotReady, Failed };
  Outcome outcome = Outcome::NotReady;
  ProbeFrame frame;     ///< valid when outcome == Frame
  std::string problem;  ///< why not, otherwise

  static Acquisition of(ProbeFrame frame) { return {Outcome::Frame, std::move(frame), {}}; }
  static Acquisition notReady(std::string why) { return {Outcome::NotReady, {}, std::move(why)}; }
  static Acquisition failed(std::string why) { return {Outcome::Failed, {}, std::move(why)}; }
};

class ProbeDriver : public Device {
 public:
  /// Size, pixel spacing and origin of the images (METHOD 1.1); known once configured.
  virtual ImageGeometry geometry() const = 0;
  /// The next frame. Only an active probe acquires (Failed otherwise).
  virtual Acquisition acquire() = 0;
};

}  // namespace sonoservo::hardware
