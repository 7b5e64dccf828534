#pragma once
// Analytic objects as implicit surfaces F(P) = 0, F < 0 inside (METHOD 7).
#include <memory>
#include <string>
#include <vector>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::phantom {

/// One primitive with a pose in the world (shape frame -> world).
class Shape {
 public:
  virtual ~Shape() = default;
  /// F at a world point; negative inside, zero on the surface.
  virtual double value(const Eigen::Vector3d& world_point) const = 0;
  /// Analytic gradient of F at a world point, in world coordinates (the outward normal direction).
  virtual Eigen::Vector3d gradient(const Eigen::Vector3d& world_point) const = 0;
  /// Radius of a world-frame ball centred at the shape origin that contains the shape.
  virtual double boundingRadius() const = 0;
  virtual std::string kind() const = 0;
  const Pose& pose() const { return world_T_shape_; }

  /// F and its gradient at a point given in the shape's own frame (gradient in the shape frame).
  /// The slicer works in this frame to avoid one rotation per evaluation; the defaults go
  /// through the world-frame functions, the built-in shapes override them.
  virtual double localValue(const Eigen::Vector3d& shape_point) const {
    return value(world_T_shape_.transform(shape_point));
  }
  virtual Eigen::Vector3d localGradient(const Eigen::Vector3d& shape_point) const {
    return world_T_shape_.rotation.transpose() * gradient(world_T_shape_.transform(shape_point));
  }
  /// True when F is a convex function (so every plane section is convex). The slicer then finds
  /// sections exactly by convex minimisation; otherwise it falls back to sampling a grid.
  virtual bool isConvex() const { return false; }

  /// F may be the maximum of several smooth pieces (the capped cylinder: side and caps). Where the
  /// active piece changes, the section's contour has a corner and the normal jumps; the slicer
  /// locates those corners from these functions. A smooth shape has one piece, F itself.
  virtual int pieceCount() const { return 1; }
  /// The piece attaining F at a shape-frame point (ties go to the piece whose gradient
  /// localGradient returns there).
  virtual int activePiece(const Eigen::Vector3d& /*shape_point*/) const { return 0; }
  /// Value and gradient (shape frame) of one smooth piece, extended beyond where it is active.
  virtual double localPieceValue(int /*piece*/, const Eigen::Vector3d& shape_point) const {
    return localValue(shape_point);
  }
  virtual Eigen::Vector3d localPieceGradient(int /*piece*/, const Eigen::Vector3d& shape_point) const {
    return localGradient(shape_point);
  }

 protected:
  explicit Shape(const Pose& world_T_shape) : world_T_shape_(world_T_shape) {}
  Pose world_T_shape_;
};

}  // namespace sonoservo::phantom
