#pragma once
// The image of a moving object (issue #13, core/object_motion.hpp): the inner imager sees the
// object at rest from D(t)^-1 world_T_probe, t read from the device's clock at each image. Sits
// under CoupledImager, so that the skin (acoustic coupling) stays where it is while the organ moves
// under it. The images taken to capture a target (captureFrameIndex) see the object at rest: the
// targets refer to it.
#include <functional>
#include <memory>

#include "sonoservo/core/object_motion.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"

namespace sonoservo::hardware::simulated {

class MovingObjectImager : public Imager {
 public:
  /// `clock`: the world time in s of the next image. Throws std::invalid_argument for a null
  /// imager or clock.
  MovingObjectImager(std::unique_ptr<Imager> inner, ObjectMotion motion, std::function<double()> clock);

  ImageGeometry geometry() const override { return inner_->geometry(); }
  cv::Mat image(const Pose& world_T_probe, std::uint64_t frame_index) override;
  std::string name() const override { return inner_->name(); }

 private:
  std::unique_ptr<Imager> inner_;
  ObjectMotion motion_;
  std::function<double()> clock_;
};

}  // namespace sonoservo::hardware::simulated
