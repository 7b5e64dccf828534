#include "corners.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace sonoservo::phantom::detail {
namespace {

constexpr int kBracketingBisections = 30;  // bracket down to ~1e-9 of the sample spacing, then Newton
constexpr int kFinalBisections = 34;       // if Newton fails: on to rounding (2^-64 of the spacing)
constexpr int kMaxCornersBetweenSamples = 4;
constexpr double kOnSurface = 1e-12;
constexpr double kNeighbourWindow = 8.0;  // W: samples moved on each side of a corner (continuity)  // |F| at a corner
                                          // (F is dimensionless, O(1) across a shape)

struct Corner {
  std::size_t interval;  ///< the corner lies between sample `interval` and the next one
  double fraction;       ///< where, in (0, 1), in the path's parametrisation
  Eigen::Vector2d point;
  BoundaryOwner before;
  BoundaryOwner after;
};

/// One end of a bracket along the contour between two samples.
struct ContourPoint {
  double s;
  Eigen::Vector2d point;
  BoundaryOwner owner;
};

/// A located corner, and the bracket end just after it (where the search for the next one resumes).
struct LocatedCorner {
  Corner corner;
  ContourPoint resume;
};

bool isCornerOf(const PlaneUnion& section, const Eigen::Vector2d& c, const BoundaryOwner& a, const BoundaryOwner& b) {
  return std::abs(a.shape->value(c)) < kOnSurface && std::abs(b.shape->value(c)) < kOnSurface &&
         section.value(c) > -kOnSurface;  // on the union's boundary: inside no other shape
}

/// The first owner change after `low` (owner low.owner) towards `high` (a different owner), found
/// by bisection on "owned by low.owner" and polished by Newton on the two pieces.
std::optional<LocatedCorner> locateCorner(const PlaneUnion& section, const BoundaryBetweenSamples& between,
                                          std::size_t k, ContourPoint low, ContourPoint high) {
  auto bisect = [&](int iterations) {
    for (int i = 0; i < iterations; ++i) {
      const double s = 0.5 * (low.s + high.s);
      const auto p = between.point(k, s);
      if (!p) return false;
      const BoundaryOwner owner = boundaryOwner(section, *p);
      (owner == low.owner ? low : high) = {s, *p, owner};
    }
    return true;
  };
  const double spacing = (high.point - low.point).norm();
  if (!bisect(kBracketingBisections)) return std::nullopt;
  const double bracket = (high.point - low.point).norm();
  // The boundary point jumps across the owner change: no corner in view but a part of the boundary
  // the path cannot see (a ray grazing a concave corner of a section that is not quite star-shaped
  // about the centre). Leave the samples as they are.
  if (bracket > 1e-6 * spacing) return std::nullopt;
  const auto solved = solveCorner(low.owner, high.owner, 0.5 * (low.point + high.point), 4.0 * bracket);
  const double slack = 1e-6 * (high.s - low.s > 0.0 ? 1.0 : 0.0) + 1e-6;
  if (solved && (*solved - low.point).norm() <= 4.0 * bracket && isCornerOf(section, *solved, low.owner, high.owner)) {
    const double fraction = between.parameter(k, *solved);
    if (fraction >= low.s - slack && fraction <= high.s + slack) {
      return LocatedCorner{{k, std::clamp(fraction, low.s, high.s), *solved, low.owner, high.owner}, high};
    }
  }
  // Nearly tangent surfaces: the bracket itself converges on the corner.
  if (!bisect(kFinalBisections)) return std::nullopt;
  return LocatedCorner{{k, low.s, low.point, low.owner, high.owner}, high};
}

/// A change of owner where the two surfaces are flush (tangent, same normal) is no corner: e.g. an
/// arm's side continuing a bar's cap. Only a jump of the normal is put in.
bool normalJumps(const Corner& corner) {
  const Eigen::Vector3d a = corner.before.shape->probePieceGradient(corner.before.piece, corner.point).normalized();
  const Eigen::Vector3d b = corner.after.shape->probePieceGradient(corner.after.piece, corner.point).normalized();
  return a.dot(b) < 1.0 - 1e-12;
}

/// Every corner between two consecutive samples with different owners, in contour order.
void cornersBetween(const PlaneUnion& section, const BoundaryBetweenSamples& between, std::size_t k, ContourPoint from,
                    const ContourPoint& to, std::vector<Corner>& corners) {
  for (int found = 0; found < kMaxCornersBetweenSamples && !(from.owner == to.owner); ++found) {
    const auto located = locateCorner(section, between, k, from, to);
    if (!located) return;  // the path cannot trace the boundary here: leave these samples as they are
    if (normalJumps(located->corner)) corners.push_back(located->corner);
    from = located->resume;
  }
}

/// Which samples the corners replace: for each corner, the nearest sample not yet taken before it
/// and after it (so that each run of replaced samples holds exactly two vertices per corner).
std::vector<bool> samplesReplacedBy(const std::vector<Corner>& corners, std::size_t samples) {
  std::vector<bool> replaced(samples, false);
  if (2 * corners.size() > samples) return replaced;  // too few samples: insert instead
  for (const Corner& corner : corners) {
    std::size_t before = corner.interval;
    while (replaced[before]) before = (before + samples - 1) % samples;
    replaced[before] = true;
    std::size_t after = (corner.interval + 1) % samples;
    while (replaced[after]) after = (after + 1) % samples;
    replaced[after] = true;
  }
  return replaced;
}

/// The kept samples and the corner pairs in contour order, rotated so that kept samples keep
/// their index (the corner copies take the replaced samples' places, METHOD 9.2 correspondence).
SectionSamples mergeCorners(const SectionSamples& samples, const std::vector<Corner>& corners) {
  const std::size_t n = samples.points.size();
  const std::vector<bool> replaced = samplesReplacedBy(corners, n);
  SectionSamples merged;
  std::optional<std::size_t> anchor_sample, anchor_position;
  std::size_t next_corner = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!replaced[k]) {
      if (!anchor_sample) anchor_sample = k, anchor_position = merged.points.size();
      merged.points.push_back(samples.points[k]);
      merged.owners.push_back(samples.owners[k]);
    }
    for (; next_corner < corners.size() && corners[next_corner].interval == k; ++next_corner) {
      const Corner& corner = corners[next_corner];
      merged.points.insert(merged.points.end(), 2, corner.point);  // bitwise equal: a zero-length edge
      merged.owners.push_back(corner.before);
      merged.owners.push_back(corner.after);
    }
  }
  if (anchor_sample) {
    const std::size_t size = merged.points.size();
    const std::size_t shift = (*anchor_position + size - *anchor_sample) % size;
    std::rotate(merged.points.begin(), merged.points.begin() + shift, merged.points.end());
    std::rotate(merged.owners.begin(), merged.owners.begin() + shift, merged.owners.end());
  }
  return merged;
}

/// Are all corners at least 2 W + 2 sample intervals apart (cyclically)? Then the vertices each
/// one moves are its own.
bool cornersAreIsolated(const std::vector<Corner>& corners, std::size_t samples) {
  const double window = 2.0 * kNeighbourWindow + 2.0;
  if (static_cast<double>(samples) < 2.0 * window) return false;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Corner& a = corners[i];
    const Corner& b = corners[(i + 1) % corners.size()];
    double gap = (static_cast<double>(b.interval) + b.fraction) - (static_cast<double>(a.interval) + a.fraction);
    if (gap <= 0.0) gap += static_cast<double>(samples);
    if (gap < window) return false;
  }
  return true;
}

/// The continuous placement. In units of the sample spacing, a corner at f = k + t maps the vertex
/// indices u near it to contour positions psi(u): psi rises with slope (W + 1) / W from the
/// sample at f - 1 - W to the corner at u = f - 1, stays at the corner until u = f + 1 (the two
/// copies, vertices k and k + 1), then rises with the same slope to the sample at f + 1 + W.
/// psi is continuous in f, so the vertices follow the corner continuously across the rays.
SectionSamples placeIsolatedCorners(const PlaneUnion& section, const SectionSamples& samples,
                                    const std::vector<Corner>& corners, const BoundaryBetweenSamples& between) {
  const std::size_t n = samples.points.size();
  const double slope = (kNeighbourWindow + 1.0) / kNeighbourWindow;
  SectionSamples placed = samples;
  auto wrap = [&](double index) {
    const double size = static_cast<double>(n);
    return static_cast<std::size_t>(std::fmod(std::fmod(index, size) + size, size));
  };
  for (const Corner& corner : corners) {
    const double f = static_cast<double>(corner.interval) + corner.fraction;
    const double flat_start = f - 1.0;
    for (double u = std::ceil(flat_start - kNeighbourWindow); u <= flat_start + 2.0 + kNeighbourWindow; u += 1.0) {
      const std::size_t vertex = wrap(u);
      double position;
      if (u < flat_start) {
        position = flat_start - kNeighbourWindow + slope * (u - flat_start + kNeighbourWindow);
      } else if (u <= flat_start + 2.0) {
        placed.points[vertex] = corner.point;
        placed.owners[vertex] = u - flat_start < 1.0 ? corner.before : corner.after;
        continue;
      } else {
        position = f + slope * (u - flat_start - 2.0);
      }
      const double ray = std::floor(position);
      if (const auto p = between.point(wrap(ray), position - ray)) {
        placed.points[vertex] = *p;
        placed.owners[vertex] = boundaryOwner(section, *p);
      }  // else keep the sample: a tiny jump instead of a hole
    }
  }
  return placed;
}

bool hasSeveralPieces(const PlaneUnion& section) {
  return section.shapes.size() > 1 || section.shapes.front()->pieceCount() > 1;
}

}  // namespace

BoundaryOwner boundaryOwner(const PlaneUnion& section, const Eigen::Vector2d& p) {
  const ShapeInPlane* shape = section.shapes[section.owner(p)];
  return {shape, shape->activePiece(p)};
}

std::optional<Eigen::Vector2d> solveCorner(const BoundaryOwner& a, const BoundaryOwner& b, Eigen::Vector2d p,
                                           double max_step) {
  constexpr int kIterations = 20;
  for (int i = 0; i < kIterations; ++i) {
    Eigen::Vector2d ga, gb;
    const Eigen::Vector2d f(a.shape->pieceValueAndPlaneGradient(a.piece, p, ga),
                            b.shape->pieceValueAndPlaneGradient(b.piece, p, gb));
    if (f.isZero(0.0)) break;
    Eigen::Matrix2d jacobian;
    jacobian << ga.transpose(), gb.transpose();
    // Surfaces meeting at a grazing angle: the corner is ill-conditioned, let the caller bisect.
    if (!(std::abs(jacobian.determinant()) > 1e-8 * ga.norm() * gb.norm())) return std::nullopt;
    const Eigen::Vector2d step = jacobian.partialPivLu().solve(f);
    if (!step.allFinite() || step.norm() > max_step) return std::nullopt;
    p -= step;
    if (step.norm() <= 1e-16 * p.norm()) break;  // quadratic convergence: the next step is rounding
  }
  return p;
}

void attachOwnersAndCorners(const PlaneUnion& section, SectionSamples& samples, const BoundaryBetweenSamples& between) {
  const std::size_t n = samples.points.size();
  samples.owners.clear();
  for (const auto& p : samples.points) samples.owners.push_back(boundaryOwner(section, p));
  if (n < 2 || !hasSeveralPieces(section)) return;
  std::vector<Corner> corners;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    if (samples.owners[k] == samples.owners[next]) continue;
    cornersBetween(section, between, k, {0.0, samples.points[k], samples.owners[k]},
                   {1.0, samples.points[next], samples.owners[next]}, corners);
  }
  if (corners.empty()) return;
  samples = cornersAreIsolated(corners, n) ? placeIsolatedCorners(section, samples, corners, between)
                                           : mergeCorners(samples, corners);
}

}  // namespace sonoservo::phantom::detail
