#include "sonoservo/estimation/normal_guard.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sonoservo::estimation {

KGuardMode parseKGuardMode(const std::string& name) {
  if (name == "clip") return KGuardMode::Clip;
  if (name == "previous") return KGuardMode::PreviousNormal;
  if (name == "off") return KGuardMode::Off;
  throw std::invalid_argument("unknown k_guard mode '" + name + "' (expected clip, previous or off)");
}

void KGuardOptions::validate() const {
  if (!(k_max > 0.0) || !std::isfinite(k_max))
    throw std::invalid_argument("k_guard option 'k_max' = " + std::to_string(k_max) + " must be finite and > 0");
}

double kMagnitude(const Eigen::Vector3d& normal) {
  const double in_plane = normal.head<2>().norm();
  return in_plane > 0.0 ? std::abs(normal.z()) / in_plane : std::numeric_limits<double>::infinity();
}

NormalGuard::NormalGuard(const KGuardOptions& options) : options_(options) { options_.validate(); }

Eigen::Vector3d NormalGuard::clipped(const Eigen::Vector3d& normal, const Eigen::Vector2d& tangent) const {
  const double in_plane = normal.head<2>().norm();
  if (!(in_plane > 0.0) || !normal.allFinite()) return Eigen::Vector3d(tangent.y(), -tangent.x(), 0.0).normalized();
  const double z = std::copysign(options_.k_max * in_plane, normal.z());
  return Eigen::Vector3d(normal.x(), normal.y(), z).normalized();
}

int NormalGuard::apply(Eigen::Matrix3Xd& normals, const Eigen::Matrix2Xd& tangents) {
  if (tangents.cols() != normals.cols())
    throw std::invalid_argument("NormalGuard: " + std::to_string(tangents.cols()) + " tangents for " +
                                std::to_string(normals.cols()) + " normals");
  const bool have_previous = previous_.cols() == normals.cols();
  int changed = 0;
  for (Eigen::Index i = 0; i < normals.cols(); ++i) {
    const Eigen::Vector3d n = normals.col(i);
    const bool undefined = !n.allFinite() || n.squaredNorm() == 0.0;
    const bool too_steep = options_.mode != KGuardMode::Off && kMagnitude(n) > options_.k_max;
    if (!undefined && !too_steep) continue;
    ++changed;
    if ((options_.mode == KGuardMode::PreviousNormal || undefined) && have_previous &&
        previous_.col(i).squaredNorm() > 0.0)
      normals.col(i) = previous_.col(i);
    else
      normals.col(i) = clipped(n, tangents.col(i));
  }
  previous_ = normals;
  return changed;
}

}  // namespace sonoservo::estimation
