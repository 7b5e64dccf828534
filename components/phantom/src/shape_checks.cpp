#include <cmath>

#include "shape_checks.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::phantom::detail {

void requirePositive(const std::string& what, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidPhantom(what + ": expected a finite positive number, got " + std::to_string(value));
  }
}

void requireRigidPose(const Pose& pose) {
  if (!pose.allFinite()) throw InvalidPhantom("pose: not finite");
  const double orthogonality_error =
      (pose.rotation.transpose() * pose.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality_error > 1e-9 || pose.rotation.determinant() < 0.0) {
    throw InvalidPhantom("pose: rotation is not a proper rotation matrix");
  }
}

}  // namespace sonoservo::phantom::detail
