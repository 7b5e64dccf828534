#include "sonoservo/phantom/phantom.hpp"

#include <limits>

#include "sonoservo/phantom/primitives.hpp"

namespace sonoservo::phantom {
namespace {

void requireFinitePoint(const Eigen::Vector3d& p) {
  if (!p.allFinite()) throw std::invalid_argument("phantom: query point is not finite");
}

}  // namespace

void Phantom::add(std::unique_ptr<Shape> shape) {
  if (!shape) throw InvalidPhantom("phantom: cannot add a null shape");
  shapes_.push_back(std::move(shape));
}

std::size_t Phantom::owner(const Eigen::Vector3d& world_point) const {
  if (shapes_.empty()) throw InvalidPhantom("phantom: has no shapes");
  requireFinitePoint(world_point);
  std::size_t best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    const double f = shapes_[k]->value(world_point);
    if (f < best_value) {
      best_value = f;
      best = k;
    }
  }
  return best;
}

double Phantom::value(const Eigen::Vector3d& world_point) const {
  return shapes_[owner(world_point)]->value(world_point);
}

Eigen::Vector3d Phantom::gradient(const Eigen::Vector3d& world_point) const {
  return shapes_[owner(world_point)]->gradient(world_point);
}

Eigen::Vector3d Phantom::boundingCentre() const {
  if (shapes_.empty()) throw InvalidPhantom("phantom: has no shapes");
  // Centre of the axis-aligned box around the shapes' balls: cheap, and within sqrt(3) of optimal.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (const auto& shape : shapes_) {
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(shape->boundingRadius());
    low = low.cwiseMin(shape->pose().translation - reach);
    high = high.cwiseMax(shape->pose().translation + reach);
  }
  return 0.5 * (low + high);
}

double Phantom::boundingRadius() const {
  const Eigen::Vector3d centre = boundingCentre();
  double radius = 0.0;
  for (const auto& shape : shapes_) {
    radius = std::max(radius, (shape->pose().translation - centre).norm() + shape->boundingRadius());
  }
  return radius;
}

std::unique_ptr<Shape> makeSphere(double radius, const Pose& world_T_shape) {
  return std::make_unique<Sphere>(radius, world_T_shape);
}

std::unique_ptr<Shape> makeEllipsoid(const Eigen::Vector3d& semi_axes, const Pose& world_T_shape) {
  return std::make_unique<Ellipsoid>(semi_axes, world_T_shape);
}

std::unique_ptr<Shape> makeCylinder(double radius, double half_length, const Pose& world_T_shape) {
  return std::make_unique<Cylinder>(radius, half_length, world_T_shape);
}

}  // namespace sonoservo::phantom
