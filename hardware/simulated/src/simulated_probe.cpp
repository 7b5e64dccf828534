#include "sonoservo/hardware/simulated/simulated_probe.hpp"

#include <chrono>
#include <stdexcept>

namespace sonoservo::hardware::simulated {

namespace {
std::int64_t systemNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

SimulatedProbe::SimulatedProbe(std::shared_ptr<Imager> imager, PoseSource pose_source, Clock clock)
    : imager_(std::move(imager)),
      pose_source_(std::move(pose_source)),
      clock_(clock ? std::move(clock) : Clock(systemNanoseconds)) {
  if (!imager_) throw std::invalid_argument("simulated probe: no imager");
  if (!pose_source_) throw std::invalid_argument("simulated probe: no pose source");
}

Status SimulatedProbe::onConfigure() {
  next_sequence_ = 0;
  return {};
}

Acquisition SimulatedProbe::acquire() {
  if (!active()) return Acquisition::failed(name() + " probe is " + deviceStateName(deviceState()) + ", not active");
  const PoseLookup lookup = pose_source_();
  if (!lookup.world_T_probe) return Acquisition::notReady(lookup.problem.empty() ? "no probe pose" : lookup.problem);
  const Pose& pose = *lookup.world_T_probe;
  if (!pose.allFinite() || !pose.rotation.isUnitary(1e-6))
    return Acquisition::notReady("the probe pose is not a finite rigid transform");
  ProbeFrame frame;
  frame.stamp_ns = clock_();
  frame.sequence = next_sequence_++;
  frame.geometry = imager_->geometry();
  try {
    frame.image = imager_->image(pose, frame.sequence);
  } catch (const std::exception& e) {
    return Acquisition::failed(e.what());
  }
  frame.world_T_probe = pose;
  return Acquisition::of(std::move(frame));
}

}  // namespace sonoservo::hardware::simulated
