#pragma once
// A phantom: the union of analytic shapes (METHOD 7). F = min over shapes, and the normal at a
// boundary point is the gradient of the shape that owns the boundary there.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sonoservo/phantom/shape.hpp"

namespace sonoservo::phantom {

/// Raised for phantom descriptions that cannot be built (unknown type, bad radius, missing key...).
class InvalidPhantom : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Phantom {
 public:
  Phantom() = default;
  Phantom(Phantom&&) = default;
  Phantom& operator=(Phantom&&) = default;

  void add(std::unique_ptr<Shape> shape);
  bool empty() const { return shapes_.empty(); }
  const std::vector<std::unique_ptr<Shape>>& shapes() const { return shapes_; }

  /// Union: min over shapes of F (negative inside the union).
  double value(const Eigen::Vector3d& world_point) const;
  /// Index of the shape with the smallest F at this point (the owner of the boundary there).
  std::size_t owner(const Eigen::Vector3d& world_point) const;
  /// Gradient (world frame) of the owning shape's F.
  Eigen::Vector3d gradient(const Eigen::Vector3d& world_point) const;
  bool contains(const Eigen::Vector3d& world_point) const { return value(world_point) < 0.0; }
  /// A world ball (centre, radius) enclosing every shape.
  Eigen::Vector3d boundingCentre() const;
  double boundingRadius() const;

 private:
  std::vector<std::unique_ptr<Shape>> shapes_;
};

std::unique_ptr<Shape> makeSphere(double radius, const Pose& world_T_shape);
std::unique_ptr<Shape> makeEllipsoid(const Eigen::Vector3d& semi_axes, const Pose& world_T_shape);
/// Finite capped cylinder, axis along the shape's Z, from -half_length to +half_length.
std::unique_ptr<Shape> makeCylinder(double radius, double half_length, const Pose& world_T_shape);

/// Builds a phantom from the YAML of the phantom format (`shapes:` list, optional `combine: union`).
/// Throws InvalidPhantom naming the offending key or value.
Phantom phantomFromYaml(const YAML::Node& node);
Phantom loadPhantomFile(const std::string& path);

}  // namespace sonoservo::phantom
