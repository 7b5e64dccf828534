#pragma once
// The phantom restricted to the probe plane Z = 0 of {Rs}: each shape becomes a function of the
// image point p = (x, y), F(p) = F_shape(A p + b) with oP = R^T ((x, y, 0) - t) (METHOD 3.37).
#include <Eigen/Core>
#include <vector>

#include "sonoservo/phantom/shape.hpp"

namespace sonoservo::phantom::detail {

/// An axis-aligned box in the image plane.
struct Box2 {
  Eigen::Vector2d low;
  Eigen::Vector2d high;
  Box2 merged(const Box2& other) const { return {low.cwiseMin(other.low), high.cwiseMax(other.high)}; }
  double longestSide() const { return (high - low).maxCoeff(); }
};

/// One shape seen in the probe plane.
class ShapeInPlane {
 public:
  ShapeInPlane(const Shape& shape, std::size_t phantom_index, const Pose& world_T_probe);

  Eigen::Vector3d shapePoint(const Eigen::Vector2d& p) const { return in_plane_axes_ * p + probe_origin_; }
  double value(const Eigen::Vector2d& p) const { return shape_->localValue(shapePoint(p)); }
  /// (dF/dx, dF/dy): the in-plane part of s∇F.
  Eigen::Vector2d planeGradient(const Eigen::Vector2d& p) const {
    return in_plane_axes_.transpose() * shape_->localGradient(shapePoint(p));
  }
  /// F and its in-plane gradient together (one frame change instead of two).
  double valueAndPlaneGradient(const Eigen::Vector2d& p, Eigen::Vector2d& plane_gradient) const {
    const Eigen::Vector3d q = shapePoint(p);
    plane_gradient = in_plane_axes_.transpose() * shape_->localGradient(q);
    return shape_->localValue(q);
  }
  /// s∇F = sRo o∇F(oP), probe frame (METHOD 7).
  Eigen::Vector3d probeGradient(const Eigen::Vector2d& p) const {
    return shape_R_probe_.transpose() * shape_->localGradient(shapePoint(p));
  }

  /// The smooth pieces of F (Shape::pieceCount): which is active at p, and each one's value,
  /// in-plane gradient and probe-frame gradient (the normal of that part of the surface).
  int pieceCount() const { return shape_->pieceCount(); }
  int activePiece(const Eigen::Vector2d& p) const { return shape_->activePiece(shapePoint(p)); }
  double pieceValueAndPlaneGradient(int piece, const Eigen::Vector2d& p, Eigen::Vector2d& plane_gradient) const {
    const Eigen::Vector3d q = shapePoint(p);
    plane_gradient = in_plane_axes_.transpose() * shape_->localPieceGradient(piece, q);
    return shape_->localPieceValue(piece, q);
  }
  Eigen::Vector3d probePieceGradient(int piece, const Eigen::Vector2d& p) const {
    return shape_R_probe_.transpose() * shape_->localPieceGradient(piece, shapePoint(p));
  }

  /// Does the shape's bounding ball reach the plane? If not, F > 0 on the whole plane.
  bool reachesPlane() const { return disk_radius_ > 0.0; }
  /// The bounding ball's disc in the plane (centre, radius): the shape's section lies inside it.
  const Eigen::Vector2d& diskCentre() const { return disk_centre_; }
  double diskRadius() const { return disk_radius_; }
  Box2 diskBox() const;
  bool isConvex() const { return shape_->isConvex(); }
  std::size_t phantomIndex() const { return phantom_index_; }

 private:
  const Shape* shape_;
  std::size_t phantom_index_;
  Eigen::Matrix3d shape_R_probe_;
  Eigen::Matrix<double, 3, 2> in_plane_axes_;  ///< first two columns of shape_R_probe
  Eigen::Vector3d probe_origin_;               ///< the probe origin in the shape frame
  Eigen::Vector2d disk_centre_;
  double disk_radius_ = 0.0;
};

/// A union of some of those shapes (a connected section's members, or all of them).
struct PlaneUnion {
  std::vector<const ShapeInPlane*> shapes;

  /// Position in `shapes` of the smallest F at p: the owner of the boundary there.
  std::size_t owner(const Eigen::Vector2d& p) const;
  double value(const Eigen::Vector2d& p) const { return shapes[owner(p)]->value(p); }
  Eigen::Vector2d planeGradient(const Eigen::Vector2d& p) const { return shapes[owner(p)]->planeGradient(p); }
  double valueAndPlaneGradient(const Eigen::Vector2d& p, Eigen::Vector2d& plane_gradient) const {
    return shapes[owner(p)]->valueAndPlaneGradient(p, plane_gradient);
  }
  Box2 diskBox() const;
};

}  // namespace sonoservo::phantom::detail
