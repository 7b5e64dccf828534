#include "sonoservo/hardware/simulated/moving_object_imager.hpp"

#include <stdexcept>

#include "sonoservo/hardware/simulated/world_imager.hpp"

namespace sonoservo::hardware::simulated {

MovingObjectImager::MovingObjectImager(std::unique_ptr<Imager> inner, ObjectMotion motion,
                                       std::function<double()> clock)
    : inner_(std::move(inner)), motion_(std::move(motion)), clock_(std::move(clock)) {
  if (!inner_) throw std::invalid_argument("MovingObjectImager: null imager");
  if (!clock_) throw std::invalid_argument("MovingObjectImager: null clock");
}

cv::Mat MovingObjectImager::image(const Pose& world_T_probe, std::uint64_t frame_index) {
  if (frame_index >= captureFrameIndex(0)) return inner_->image(world_T_probe, frame_index);  // at rest
  return inner_->image(motion_.objectView(world_T_probe, clock_()), frame_index);
}

}  // namespace sonoservo::hardware::simulated
