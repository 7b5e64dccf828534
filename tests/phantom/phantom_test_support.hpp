#pragma once
// Shared fixtures for the phantom tests: poses and the phantom-frame value of a probe point.
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <random>

#include "sonoservo/core/pose.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::phantom::testing {

inline Pose poseOf(double x, double y, double z, double tux, double tuy, double tuz) {
  Vector6d v;
  v << x, y, z, tux, tuy, tuz;
  return Pose::fromVector(v);
}

/// A probe pose whose plane passes at `offset` from the world origin with a random orientation.
inline Pose randomProbePose(std::mt19937& rng, double max_offset) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d rotation_vector(unit(rng) * 1.5, unit(rng) * 1.5, unit(rng) * 1.5);
  Pose pose = Pose::fromVector((Vector6d() << 0, 0, 0, rotation_vector).finished());
  // Slide the probe in its own plane (changes nothing about the section) and off it by the offset.
  const Eigen::Vector3d in_probe(unit(rng) * 0.02, unit(rng) * 0.02, unit(rng) * max_offset);
  pose.translation = -(pose.rotation * in_probe);
  return pose;
}

inline Eigen::Vector3d worldPoint(const Pose& world_T_probe, const Eigen::Vector2d& image_point) {
  return world_T_probe.transform(Eigen::Vector3d(image_point.x(), image_point.y(), 0.0));
}

inline double signedAreaOf(const std::vector<Eigen::Vector2d>& points) {
  double twice = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    const auto& q = points[(k + 1) % points.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

/// A smooth surface of the phantom: one shape, one piece of its F (Shape::pieceCount).
struct SurfacePiece {
  std::size_t shape = 0;
  int piece = 0;
  bool operator==(const SurfacePiece&) const = default;
};

/// The piece that owns the phantom's boundary at a world point (lowest F, then its active piece).
inline SurfacePiece surfacePieceAt(const Phantom& phantom, const Eigen::Vector3d& world) {
  const std::size_t k = phantom.owner(world);
  const Shape& shape = *phantom.shapes()[k];
  return {k, shape.activePiece(shape.pose().inverseTransform(world))};
}

/// That piece's unit normal at a world point, in the probe frame.
inline Eigen::Vector3d pieceNormalInProbe(const Phantom& phantom, const Pose& world_T_probe, const SurfacePiece& piece,
                                          const Eigen::Vector3d& world) {
  const Shape& shape = *phantom.shapes()[piece.shape];
  const Eigen::Vector3d local_gradient = shape.localPieceGradient(piece.piece, shape.pose().inverseTransform(world));
  return (world_T_probe.rotation.transpose() * shape.pose().rotation * local_gradient).normalized();
}

/// Is `normal` the unit normal (probe frame) of some surface piece that passes through the point?
inline bool isNormalOfASurfaceThrough(const Phantom& phantom, const Pose& world_T_probe, const Eigen::Vector3d& world,
                                      const Eigen::Vector3d& normal) {
  for (std::size_t k = 0; k < phantom.shapes().size(); ++k) {
    const Shape& shape = *phantom.shapes()[k];
    const Eigen::Vector3d local = shape.pose().inverseTransform(world);
    for (int piece = 0; piece < shape.pieceCount(); ++piece) {
      if (std::abs(shape.localPieceValue(piece, local)) > 1e-11) continue;
      const Eigen::Vector3d n = pieceNormalInProbe(phantom, world_T_probe, {k, piece}, world);
      if ((n - normal).norm() < 1e-12) return true;
    }
  }
  return false;
}

/// Vertex i is one of the two copies of a corner (equal to a neighbour).
inline bool isCornerCopy(const std::vector<Eigen::Vector2d>& points, std::size_t i) {
  const std::size_t n = points.size();
  return points[i] == points[(i + 1) % n] || points[i] == points[(i + n - 1) % n];
}

/// Starts of the corner pairs: indices i with points[i] == points[i + 1] (cyclic).
inline std::vector<std::size_t> cornerPairStarts(const std::vector<Eigen::Vector2d>& points) {
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i] == points[(i + 1) % points.size()]) starts.push_back(i);
  }
  return starts;
}

/// The normal vertex i must carry: the owner's at an ordinary vertex; at a corner copy, the normal
/// of the surface on its own side (the owner at the neighbouring vertex on that side). nullopt
/// when that neighbour is itself a corner copy (adjacent corners) or i is a middle copy.
inline std::optional<Eigen::Vector3d> expectedVertexNormal(const Phantom& phantom, const Pose& world_T_probe,
                                                           const std::vector<Eigen::Vector2d>& points, std::size_t i) {
  const std::size_t n = points.size(), previous = (i + n - 1) % n, next = (i + 1) % n;
  const Eigen::Vector3d world = worldPoint(world_T_probe, points[i]);
  const bool same_as_next = points[i] == points[next], same_as_previous = points[i] == points[previous];
  if (!same_as_next && !same_as_previous) {
    return (world_T_probe.rotation.transpose() * phantom.gradient(world)).normalized();
  }
  if (same_as_next && same_as_previous) return std::nullopt;
  const std::size_t side = same_as_next ? previous : next;
  if (isCornerCopy(points, side)) return std::nullopt;
  return pieceNormalInProbe(phantom, world_T_probe, surfacePieceAt(phantom, worldPoint(world_T_probe, points[side])),
                            world);
}

}  // namespace sonoservo::phantom::testing
