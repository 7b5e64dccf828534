#pragma once
// Argument checks shared by the primitive constructors; they throw InvalidPhantom naming the field.
#include <string>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::phantom::detail {

/// Throws unless value is finite and > 0.
void requirePositive(const std::string& what, double value);
/// Throws unless the pose is finite and its rotation orthonormal with determinant +1.
void requireRigidPose(const Pose& pose);

}  // namespace sonoservo::phantom::detail
