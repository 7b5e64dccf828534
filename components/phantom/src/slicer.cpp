// Sections of the phantom by the probe plane (METHOD 7). All shapes built in are convex, so a
// section is a union of convex pieces: each piece is found exactly by convex minimisation of its
// shape's F over the plane, touching pieces are grouped into connected sections, and each section
// is sampled by polar ray casting (METHOD 7.2) at uniform arc length, or by the grid path when it
// is not star-shaped.
// Phantoms holding a non-convex shape use the grid for the topology.
#include "sonoservo/phantom/slicer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "convex_search.hpp"
#include "grid_slicer.hpp"
#include "plane_restriction.hpp"
#include "polar_slicer.hpp"
#include "polygon_measures.hpp"

namespace sonoservo::phantom {
namespace {

using detail::BoundaryOwner;
using detail::Box2;
using detail::PlaneUnion;
using detail::SectionSamples;
using detail::ShapeInPlane;

constexpr int kGridResolution = 256;  // cells along the longer side of a fallback grid

/// A shape's convex section: where F is lowest in the plane (an interior point when it cuts).
struct ConvexPiece {
  const ShapeInPlane* shape;
  detail::PlaneMinimum deepest;
};

void validateInputs(const Phantom& phantom, const Pose& world_T_probe, const SliceOptions& options) {
  if (phantom.empty()) throw std::invalid_argument("slice: the phantom has no shapes");
  if (!world_T_probe.allFinite()) throw std::invalid_argument("slice: probe pose is not finite");
  const Eigen::Matrix3d& R = world_T_probe.rotation;
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 || R.determinant() < 0.0) {
    throw std::invalid_argument("slice: probe pose rotation is not a proper rotation matrix");
  }
  if (options.points < 3) {
    throw std::invalid_argument("slice: options.points must be at least 3, got " + std::to_string(options.points));
  }
  if (options.polar_centre && !options.polar_centre->allFinite()) {
    throw std::invalid_argument("slice: options.polar_centre is not finite");
  }
}

[[noreturn]] void throwNoSection(const Pose& world_T_probe) {
  const Vector6d v = world_T_probe.toVector();
  throw NoSection("probe plane does not cut the phantom (probe pose [" + std::to_string(v[0]) + ", " +
                  std::to_string(v[1]) + ", " + std::to_string(v[2]) + ", " + std::to_string(v[3]) + ", " +
                  std::to_string(v[4]) + ", " + std::to_string(v[5]) + "])");
}

bool discsOverlap(const ShapeInPlane& a, const ShapeInPlane& b) {
  return (a.diskCentre() - b.diskCentre()).norm() < a.diskRadius() + b.diskRadius();
}

/// Two convex pieces touch iff max(F_a, F_b), convex too, goes negative somewhere.
bool piecesOverlap(const ShapeInPlane& a, const ShapeInPlane& b) {
  if (!discsOverlap(a, b)) return false;
  const Box2 box{a.diskBox().low.cwiseMax(b.diskBox().low), a.diskBox().high.cwiseMin(b.diskBox().high)};
  auto both = [&](const Eigen::Vector2d& p) { return std::max(a.value(p), b.value(p)); };
  return detail::minimiseOnBox(both, box).value < 0.0;
}

/// Connected groups of overlapping pieces (union-find over the pairs).
std::vector<std::vector<ConvexPiece>> groupTouchingPieces(const std::vector<ConvexPiece>& pieces) {
  std::vector<std::size_t> parent(pieces.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      if (root(i) != root(j) && piecesOverlap(*pieces[i].shape, *pieces[j].shape)) parent[root(i)] = root(j);
    }
  }
  std::vector<std::vector<ConvexPiece>> groups(pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) groups[root(k)].push_back(pieces[k]);
  std::erase_if(groups, [](const auto& group) { return group.empty(); });
  return groups;
}

/// The fallback for one connected section. Features thinner than a grid cell can fold the
/// resampled outline; a finer grid is tried before giving up.
SectionSamples gridSection(const PlaneUnion& section, int points) {
  const Box2 box = section.diskBox();
  for (const int resolution : {kGridResolution, 4 * kGridResolution}) {
    auto outlines = detail::traceOutlines(section, box, resolution);
    if (outlines.empty()) continue;
    auto largest = std::max_element(outlines.begin(), outlines.end(), [](const auto& a, const auto& b) {
      return std::abs(detail::polygonAreaCentroid(a).area) < std::abs(detail::polygonAreaCentroid(b).area);
    });
    SectionSamples samples = detail::resampleOutline(section, *largest, points, box.longestSide() / resolution);
    if (!isSelfIntersecting(samples.points)) return samples;
  }
  throw UnsupportedSection("slice: a section that is not star-shaped has features too fine to resolve");
}

/// Samples one connected section: about the caller's polar centre if it lies inside, else about the
/// recentred centroid; the grid path when the section is not star-shaped about that centre.
SectionSamples sampleSection(const PlaneUnion& section, const Eigen::Vector2d& seed, const SliceOptions& options,
                             bool convex_shapes, bool& used_polar_centre) {
  std::optional<SectionSamples> samples;
  if (options.polar_centre && section.value(*options.polar_centre) < 0.0) {
    used_polar_centre = true;
    samples = detail::arcLengthSection(section, *options.polar_centre, options.points, convex_shapes);
  } else {
    samples = detail::polarSection(section, seed, options.points, convex_shapes);
  }
  return samples ? std::move(*samples) : gridSection(section, options.points);
}

std::vector<SectionSamples> convexSections(const std::vector<ShapeInPlane>& in_plane, const SliceOptions& options,
                                           bool& used_polar_centre) {
  std::vector<ConvexPiece> pieces;
  for (const auto& shape : in_plane) {
    const auto deepest =
        detail::minimiseOnBox([&](const Eigen::Vector2d& p) { return shape.value(p); }, shape.diskBox());
    if (deepest.value < 0.0) pieces.push_back({&shape, deepest});
  }
  std::vector<SectionSamples> sections;
  for (const auto& group : groupTouchingPieces(pieces)) {
    PlaneUnion section;
    for (const auto& piece : group) section.shapes.push_back(piece.shape);
    const auto deepest = std::min_element(
        group.begin(), group.end(), [](const auto& a, const auto& b) { return a.deepest.value < b.deepest.value; });
    sections.push_back(sampleSection(section, deepest->deepest.point, options, true, used_polar_centre));
  }
  return sections;
}

/// Any shapes: the connected sections come from a grid of the sign of F over all the discs.
std::vector<SectionSamples> sampledSections(const std::vector<ShapeInPlane>& in_plane, const SliceOptions& options,
                                            bool& used_polar_centre) {
  PlaneUnion all;
  for (const auto& shape : in_plane) all.shapes.push_back(&shape);
  const double grid_step = all.diskBox().longestSide() / kGridResolution;
  std::vector<SectionSamples> sections;
  for (const auto& outline : detail::traceOutlines(all, all.diskBox(), kGridResolution)) {
    const Eigen::Vector2d centroid = detail::polygonAreaCentroid(outline).centroid;
    std::optional<SectionSamples> samples;
    if (options.polar_centre && all.value(*options.polar_centre) < 0.0 &&
        detail::polygonContains(outline, *options.polar_centre)) {
      used_polar_centre = true;
      samples = detail::arcLengthSection(all, *options.polar_centre, options.points, false);
    } else if (all.value(centroid) < 0.0) {
      samples = detail::polarSection(all, centroid, options.points, false);
    }
    if (!samples) samples = detail::resampleOutline(all, outline, options.points, grid_step);
    if (isSelfIntersecting(samples->points)) {
      throw UnsupportedSection("slice: a section that is not star-shaped has features too fine to resolve");
    }
    sections.push_back(std::move(*samples));
  }
  return sections;
}

Contour toContour(const SectionSamples& samples) {
  Contour contour;
  contour.points = samples.points;
  contour.normals.reserve(samples.points.size());
  for (std::size_t k = 0; k < samples.points.size(); ++k) {
    const BoundaryOwner& owner = samples.owners[k];  // at a corner, the side this copy belongs to
    contour.normals.push_back(owner.shape->probePieceGradient(owner.piece, samples.points[k]).normalized());
  }
  return contour;
}

}  // namespace

std::vector<Contour> slice(const Phantom& phantom, const Pose& world_T_probe, const SliceOptions& options) {
  validateInputs(phantom, world_T_probe, options);
  std::vector<ShapeInPlane> in_plane;  // the shapes whose bounding ball reaches the plane
  for (std::size_t k = 0; k < phantom.shapes().size(); ++k) {
    ShapeInPlane shape(*phantom.shapes()[k], k, world_T_probe);
    if (shape.reachesPlane()) in_plane.push_back(shape);
  }
  if (in_plane.empty()) throwNoSection(world_T_probe);
  const bool all_convex = std::all_of(in_plane.begin(), in_plane.end(), [](const auto& s) { return s.isConvex(); });
  bool used_polar_centre = false;
  const std::vector<SectionSamples> sections = all_convex ? convexSections(in_plane, options, used_polar_centre)
                                                          : sampledSections(in_plane, options, used_polar_centre);
  if (sections.empty()) throwNoSection(world_T_probe);
  if (options.polar_centre && !used_polar_centre) {
    throw std::invalid_argument("slice: options.polar_centre lies outside every section");
  }
  std::vector<Contour> contours;
  for (const auto& samples : sections) contours.push_back(toContour(samples));
  std::sort(contours.begin(), contours.end(), [](const Contour& a, const Contour& b) {
    return detail::polygonAreaCentroid(a.points).area > detail::polygonAreaCentroid(b.points).area;
  });
  return contours;
}

std::vector<Eigen::Vector3d> normalsAt(const Phantom& phantom, const Pose& world_T_probe,
                                       const std::vector<Eigen::Vector2d>& image_points) {
  if (phantom.empty()) throw std::invalid_argument("normalsAt: the phantom has no shapes");
  if (!world_T_probe.allFinite()) throw std::invalid_argument("normalsAt: probe pose is not finite");
  std::vector<Eigen::Vector3d> normals;
  normals.reserve(image_points.size());
  for (std::size_t k = 0; k < image_points.size(); ++k) {
    if (!image_points[k].allFinite()) {
      throw std::invalid_argument("normalsAt: image point " + std::to_string(k) + " is not finite");
    }
    // s∇F = sRw w∇F(wP), the owner's gradient (METHOD 7).
    const Eigen::Vector3d world_point = world_T_probe.transform({image_points[k].x(), image_points[k].y(), 0.0});
    const Eigen::Vector3d normal = world_T_probe.rotation.transpose() * phantom.gradient(world_point);
    if (!(normal.norm() > 0.0)) {
      throw std::invalid_argument("normalsAt: the surface gradient vanishes at image point " + std::to_string(k));
    }
    normals.push_back(normal.normalized());
  }
  return normals;
}

}  // namespace sonoservo::phantom
