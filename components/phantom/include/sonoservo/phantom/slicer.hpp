#pragma once
// Sections of a phantom by the probe's image plane (the plane Z = 0 of {Rs}), METHOD 7.
#include <optional>
#include <stdexcept>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::phantom {

/// Raised when the image plane does not cut the phantom.
class NoSection : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Raised when a section exists but one closed contour cannot describe it (a section with a hole).
class UnsupportedSection : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SliceOptions {
  /// Vertices per contour. A corner (the normal jumps: union of shapes, cylinder rim) appears as
  /// two consecutive vertices at the same point, one per side's normal, within that count; only
  /// when the corners outnumber points / 2 is the count larger (README, "Corners").
  int points = 400;
  /// Each section is sampled at uniform arc length, P_0 where the +X ray from its centroid crosses
  /// it, counter-clockwise (METHOD 7.2/9.2). If set, the rays are cast from this probe-frame point
  /// instead of the centroid (P_0 on its +X ray, still uniform arc length). Keeps the sampling
  /// anchored across nearby poses, which finite-difference tests need.
  std::optional<Eigen::Vector2d> polar_centre = std::nullopt;
};

/// Every section cut by the probe plane at world_T_probe, as counter-clockwise contours in the
/// probe frame (metres) with the exact unit surface normal at each vertex (probe frame).
/// Sections are ordered by decreasing area. Throws NoSection when the plane misses the phantom,
/// std::invalid_argument for bad input (points < 3, non-finite pose or polar_centre, empty phantom,
/// a polar_centre outside every section).
/// Star-shaped sections (every section of a single sphere, ellipsoid or cylinder; most unions) use
/// polar ray casting (METHOD 7.2) at uniform arc length and vary smoothly with the pose. Other sections fall back to a
/// grid outline projected onto the surface and resampled by arc length (exact vertices and
/// normals, but the sampling is not smooth in the pose).
std::vector<Contour> slice(const Phantom& phantom, const Pose& world_T_probe, const SliceOptions& options = {});

/// Exact surface normals (unit, probe frame) at given probe-frame image points, from the owning
/// shape's gradient (METHOD 7: s∇F = R o∇F(oP)).
std::vector<Eigen::Vector3d> normalsAt(const Phantom& phantom, const Pose& world_T_probe,
                                       const std::vector<Eigen::Vector2d>& image_points);

}  // namespace sonoservo::phantom
