#include "sonoservo/phantom/conic_section.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sonoservo/phantom/primitives.hpp"

namespace sonoservo::phantom {

double ConicSection::area() const { return std::numbers::pi * kappa / std::sqrt(Q2.determinant()); }

double ConicSection::radiusAt(double theta) const {
  const Eigen::Vector2d direction(std::cos(theta), std::sin(theta));
  return std::sqrt(kappa / direction.dot(Q2 * direction));
}

Eigen::Vector2d ConicSection::pointAt(double theta) const {
  return centre + radiusAt(theta) * Eigen::Vector2d(std::cos(theta), std::sin(theta));
}

Eigen::Vector3d ConicSection::unitNormalAt(const Eigen::Vector2d& image_point) const {
  const Eigen::Vector3d u(image_point.x() - t.x(), image_point.y() - t.y(), -t.z());
  return (Q * u).normalized();
}

ConicSection conicSection(const Eigen::Matrix3d& M, const Pose& world_T_object, const Pose& world_T_probe) {
  if (!M.allFinite() || !world_T_object.allFinite() || !world_T_probe.allFinite()) {
    throw std::invalid_argument("conicSection: quadric or poses not finite");
  }
  const Pose probe_T_object = world_T_probe.inverse() * world_T_object;
  ConicSection section;
  section.Q = probe_T_object.rotation * M * probe_T_object.rotation.transpose();  // METHOD 7.1
  section.t = probe_T_object.translation;
  section.Q2 = section.Q.topLeftCorner<2, 2>();
  const Eigen::LLT<Eigen::Matrix2d> q2_factor(section.Q2);
  const double trace = section.Q2.trace();
  if (q2_factor.info() != Eigen::Success || !(section.Q2.determinant() > 1e-12 * trace * trace)) {
    throw std::invalid_argument("conicSection: Q2 is not positive definite (the section is not an ellipse)");
  }
  const Eigen::Vector2d q = section.Q.topRightCorner<2, 1>();
  const Eigen::Vector2d q2_inv_q = q2_factor.solve(q);
  const double tz = section.t.z();
  section.centre = section.t.head<2>() + tz * q2_inv_q;
  section.kappa = 1.0 - tz * tz * (section.Q(2, 2) - q.dot(q2_inv_q));
  return section;
}

ConicSection conicSection(const Shape& shape, const Pose& world_T_probe) {
  if (const auto* sphere = dynamic_cast<const Sphere*>(&shape)) {
    return conicSection(Eigen::Matrix3d::Identity() / (sphere->radius() * sphere->radius()), shape.pose(),
                        world_T_probe);
  }
  if (const auto* ellipsoid = dynamic_cast<const Ellipsoid*>(&shape)) {
    const Eigen::Matrix3d M = ellipsoid->semiAxes().cwiseAbs2().cwiseInverse().asDiagonal();
    return conicSection(M, shape.pose(), world_T_probe);
  }
  throw std::invalid_argument("conicSection: shape kind '" + shape.kind() +
                              "' is not a sphere or ellipsoid (use the M overload for an infinite cylinder)");
}

}  // namespace sonoservo::phantom
