// sonoservo_msgs/NormalField (estimation -> servo): the servo's contourOf() and one frame through
// the servo state machine (features, interaction rows, control law) on a 3-feature target.
#include "cdr_harness.hpp"
#include "message_conversion.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sonoservo::fuzz::runCdrTarget<sonoservo_msgs::msg::dds_::NormalField_>(data, size, [](const auto& field) {
    sonoservo::pipeline::ServoFrame frame;
    frame.sequence = field.frame_sequence();
    frame.sections.push_back(sonoservo::control::contourOf(field));
    sonoservo::pipeline::ServoStateMachine machine{sonoservo::pipeline::ServoSettings{}};
    sonoservo::pipeline::ServoTargetSpec target;
    target.s_star = Eigen::VectorXd::Zero(3);
    machine.setTarget(target);
    const auto step = machine.onFrame(frame);
    // Whatever the frame, the command is finite (a bad frame faults with a zero command).
    if (!step.command.allFinite()) std::abort();
    volatile std::size_t sink = sonoservo::control::toStatusMessage(step).fault_reason().size();
    (void)sink;
  });
}
