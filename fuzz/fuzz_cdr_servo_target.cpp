// sonoservo_msgs/ServoTarget (mission -> servo): s* from the message into the servo state machine
// (which checks its length against the feature set), or the target pose through fromPoseMsg.
#include "cdr_harness.hpp"
#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/graph/message_conversions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::ServoTarget_>(data, size, [](const auto& t) {
    sonoservo::pipeline::ServoTargetSpec spec;  // as ServoComponent::onTarget
    spec.id = static_cast<int>(t.target_id());
    if (t.tolerance() > 0) spec.tolerance = t.tolerance();
    if (!t.s_star().empty()) {
      spec.s_star = Eigen::Map<const Eigen::VectorXd>(t.s_star().data(), static_cast<Eigen::Index>(t.s_star().size()));
    } else if (t.has_pose()) {
      const sonoservo::Pose pose = sonoservo::graph::fromPoseMsg(t.pose());
      if (!pose.allFinite()) std::abort();
      return;
    } else {
      return;
    }
    sonoservo::pipeline::ServoStateMachine machine{sonoservo::pipeline::ServoSettings{}};
    machine.setTarget(spec);
  });
}
