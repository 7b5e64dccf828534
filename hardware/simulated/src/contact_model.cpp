#include "sonoservo/hardware/simulated/contact_model.hpp"

#include <algorithm>
#include <tuple>
#include <utility>

namespace sonoservo::hardware::simulated {
namespace {

/// [from, to] of the part of [a, b] where value + slope * x > 0 (empty: from >= to).
std::pair<double, double> positivePart(double a, double b, double value, double slope) {
  if (slope == 0.0) return value > 0.0 ? std::pair{a, b} : std::pair{a, a};
  const double root = -value / slope;
  return slope > 0.0 ? std::pair{std::max(a, root), b} : std::pair{a, std::min(b, root)};
}

}  // namespace

ContactModel::ContactModel(const config::ContactSettings& settings)
    : settings_(settings), point_(settings.point), normal_(settings.normal) {
  settings_.validate();
}

ContactState ContactModel::at(const Pose& world_T_probe, const Twist& body_twist) const {
  const Eigen::Matrix3d& R = world_T_probe.rotation;
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  // delta(x) = d0 + g x; its rate (face point velocity R (v + w x (x ex))) = r0 + h x.
  const double d0 = depthOf(world_T_probe.translation);
  const double g = -normal_.dot(R * ex);
  const double r0 = -normal_.dot(R * body_twist.head<3>());
  const double h = -normal_.dot(R * body_twist.tail<3>().cross(ex));
  const double half = settings_.face_width / 2;
  ContactState state;
  state.penetration = d0;
  std::tie(state.coupled_from, state.coupled_to) = positivePart(-half, half, d0, g);
  if (!state.inContact()) return state;
  // Line pressure q(x) = A + B x on the coupled part, clamped at zero (tissue does not pull).
  const double k = settings_.stiffness / settings_.face_width, c = settings_.damping / settings_.face_width;
  const double A = k * d0 + c * r0, B = k * g + c * h;
  const auto [x0, x1] = positivePart(state.coupled_from, state.coupled_to, A, B);
  if (!(x1 > x0)) return state;
  const double force = A * (x1 - x0) + B * (x1 * x1 - x0 * x0) / 2;                           // integral of q
  const double moment = A * (x1 * x1 - x0 * x0) / 2 + B * (x1 * x1 * x1 - x0 * x0 * x0) / 3;  // of x q
  const Eigen::Vector3d n_probe = R.transpose() * normal_;
  state.wrench.head<3>() = force * n_probe;
  state.wrench.tail<3>() = moment * ex.cross(n_probe);  // sum of (x ex) x (q n) dx
  return state;
}

bool ContactModel::imaged(const ContactState& state, const Pose& world_T_probe, const Eigen::Vector2d& p) const {
  if (!state.inContact() || !(p.x() >= state.coupled_from && p.x() <= state.coupled_to)) return false;
  return depthOf(world_T_probe.transform(Eigen::Vector3d(p.x(), p.y(), 0.0))) > 0.0;
}

}  // namespace sonoservo::hardware::simulated
