#pragma once
// Moving data between the DDS messages and the servo core (no maths here).
#include <sonoservo/runtime/messages.hpp>

#include <chrono>
#include <string>
#include <vector>

#include "sonoservo/pipeline/servo_state_machine.hpp"
#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/graph/message_conversions.hpp"

namespace sonoservo::control {

using pipeline::ServoStep;

namespace msgs = sonoservo_msgs::msg::dds_;
namespace geometry = geometry_msgs::msg::dds_;

// Stamps, poses and twists: sonoservo/graph/message_conversions.hpp (graph::toTimeMsg, fromTwistMsg, ...).

/// The contour a NormalField carries (its `points`, one per normal). Throws std::invalid_argument
/// when the field has no points, a different number of points and normals, or non-finite values.
Contour contourOf(const msgs::NormalField_& field);

msgs::ServoFeatures_ toFeaturesMessage(const ServoStep& step, const std::vector<std::string>& labels,
                                       std::uint32_t frame_sequence, const builtin_interfaces::msg::dds_::Time_& stamp);
msgs::ServoStatus_ toStatusMessage(const ServoStep& step);

}  // namespace sonoservo::control
