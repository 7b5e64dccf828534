#pragma once
// What the simulated probes image: a scalar field over the world, negative inside the object and
// positive outside (an implicit surface F, METHOD 7). Phantoms, label volumes and test shapes all
// provide one, so the probe simulators never know where the object came from.
#include <Eigen/Core>
#include <functional>
#include <memory>

#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::imaging {

class ObjectField {
 public:
  virtual ~ObjectField() = default;
  /// F at a world point (metres): < 0 inside, > 0 outside; only the sign is used for imaging.
  virtual double value(const Eigen::Vector3d& world_point) const = 0;
  bool contains(const Eigen::Vector3d& world_point) const { return value(world_point) < 0.0; }
};

/// Wraps any callable F(world point).
class FunctionField : public ObjectField {
 public:
  explicit FunctionField(std::function<double(const Eigen::Vector3d&)> function);
  double value(const Eigen::Vector3d& world_point) const override { return function_(world_point); }

 private:
  std::function<double(const Eigen::Vector3d&)> function_;
};

/// A label volume seen as an object: inside where the trilinear label exceeds `threshold`
/// (0.5 for 0/1 labels). Outside the volume counts as outside the object.
class LabelVolumeField : public ObjectField {
 public:
  explicit LabelVolumeField(std::shared_ptr<const Volume> labels, double threshold = 0.5);
  double value(const Eigen::Vector3d& world_point) const override;
  const Volume& volume() const { return *labels_; }

 private:
  std::shared_ptr<const Volume> labels_;
  double threshold_;
};

/// F of an ellipsoid (semi-axes in metres) posed in the world, scaled so that |F| is roughly a
/// relative distance: F = |diag(1/a) oP| - 1 (METHOD 7.1 up to a monotonic map).
double ellipsoidField(const Eigen::Vector3d& world_point, const Eigen::Vector3d& semi_axes, const Pose& world_T_shape);

}  // namespace sonoservo::imaging
