#include "sonoservo/core/features.hpp"

#include <cmath>

#include "sonoservo/core/pose.hpp"

namespace sonoservo {
inline namespace core {
namespace {

constexpr std::array<std::string_view, kFeatureCount> kNames = {
    "xg", "yg", "alpha", "sqrt_a", "l1", "l1_over_sqrt_a", "phi1", "phi2", "i3_over_a5", "i4_over_a5"};
// Relative thresholds below which a feature's denominator is treated as zero (METHOD 12.3).
constexpr double kIsotropyTolerance = 1e-9;   // D / (mu20 + mu02): alpha, l1 rows, phi1
constexpr double kSymmetryTolerance = 1e-12;  // I4 / a^5: phi2 (third-order moments ~ 0)

struct CentralRows {
  RowVector6d xg, yg, mu20, mu02, mu11, mu30, mu03, mu21, mu12;
};

// Chain rule of METHOD 5.1-5.2 on the raw-moment rows.
CentralRows centralRows(const CentralMoments& c, double a, const MomentInteraction& L) {
  const double xg = c.xg, yg = c.yg;
  CentralRows r;
  r.xg = (L(1, 0) - xg * L(0, 0)) / a;
  r.yg = (L(0, 1) - yg * L(0, 0)) / a;
  r.mu20 = L(2, 0) - 2 * xg * L(1, 0) + xg * xg * L(0, 0);
  r.mu02 = L(0, 2) - 2 * yg * L(0, 1) + yg * yg * L(0, 0);
  r.mu11 = L(1, 1) - yg * L(1, 0) - xg * L(0, 1) + xg * yg * L(0, 0);
  r.mu30 = L(3, 0) - 3 * xg * L(2, 0) + 3 * xg * xg * L(1, 0) - xg * xg * xg * L(0, 0) - 3 * c(2, 0) * r.xg;
  r.mu03 = L(0, 3) - 3 * yg * L(0, 2) + 3 * yg * yg * L(0, 1) - yg * yg * yg * L(0, 0) - 3 * c(0, 2) * r.yg;
  r.mu21 = L(2, 1) - 2 * xg * L(1, 1) - yg * L(2, 0) + xg * xg * L(0, 1) + 2 * xg * yg * L(1, 0) -
           xg * xg * yg * L(0, 0) - 2 * c(1, 1) * r.xg - c(2, 0) * r.yg;
  r.mu12 = L(1, 2) - 2 * yg * L(1, 1) - xg * L(0, 2) + yg * yg * L(1, 0) + 2 * xg * yg * L(0, 1) -
           xg * yg * yg * L(0, 0) - c(0, 2) * r.xg - 2 * c(1, 1) * r.yg;
  return r;
}

// The combinations of central moments the features are built from (METHOD 5.3-5.8), derived once
// and shared by the values and their rows.
struct MomentInvariants {
  double mu20, mu02, mu11, diff, I2, D;  // second order: diff = mu20 - mu02, I2 = D^2
  double A3, B3, C3, D3, I3, I4;         // third order (5.8)

  explicit MomentInvariants(const CentralMoments& c)
      : mu20(c(2, 0)),
        mu02(c(0, 2)),
        mu11(c(1, 1)),
        diff(mu20 - mu02),
        I2(diff * diff + 4 * mu11 * mu11),
        D(std::sqrt(I2)),
        A3(c(3, 0) - 3 * c(1, 2)),
        B3(3 * c(2, 1) - c(0, 3)),
        C3(c(3, 0) + c(1, 2)),
        D3(c(2, 1) + c(0, 3)),
        I3(A3 * A3 + B3 * B3),
        I4(C3 * C3 + D3 * D3) {}
};

void setValues(SectionFeatures& out, const MomentInvariants& m, double a) {
  const double l1 = std::sqrt((2 / a) * (m.mu20 + m.mu02 + m.D));  // (5.11)
  auto& v = out.value;
  v[0] = out.central.xg;
  v[1] = out.central.yg;
  v[2] = 0.5 * std::atan2(2 * m.mu11, m.diff);  // (5.4) with the erratum of METHOD 5.3
  v[3] = std::sqrt(a);
  v[4] = l1;
  v[5] = l1 / std::sqrt(a);
  v[6] = (m.mu11 * m.mu11 - m.mu20 * m.mu02) / m.I2;  // (5.8): I1 / I2
  v[7] = m.I3 / m.I4;
  // The third-order invariants normalised by the area (project): dimensionless, invariant to
  // in-plane rotation and scale like phi2, but with a denominator that never vanishes, so they are
  // defined (and smooth) on every section, centrally symmetric ones included (where they are 0).
  v[8] = m.I3 / std::pow(a, 5);
  v[9] = m.I4 / std::pow(a, 5);
  if (m.D <= kIsotropyTolerance * (m.mu20 + m.mu02)) {
    const std::string why = "the section has isotropic inertia (mu20 = mu02, mu11 = 0)";
    out.undefined_reason[2] = "alpha is undefined: " + why;
    out.undefined_reason[4] = "l1 has no interaction row: " + why;
    out.undefined_reason[5] = "l1_over_sqrt_a has no interaction row: " + why;
    out.undefined_reason[6] = "phi1 is undefined: " + why;
  }
  if (m.I4 <= kSymmetryTolerance * std::pow(a, 5))
    out.undefined_reason[7] = "phi2 is undefined: the section is centrally symmetric (third-order moments vanish)";
}

void setRows(SectionFeatures& out, const MomentInvariants& m, double a, const CentralRows& r, const RowVector6d& L00) {
  const double l1 = out.value[4];
  const RowVector6d dDiff = r.mu20 - r.mu02;
  auto& L = out.interaction;
  L[0] = r.xg;  // (3.48)
  L[1] = r.yg;
  L[2] = (m.diff * r.mu11 - m.mu11 * dDiff) / m.I2;                     // METHOD 5.3
  L[3] = L00 / (2 * std::sqrt(a));                                      // METHOD 5.4
  const RowVector6d LD = (m.diff * dDiff + 4 * m.mu11 * r.mu11) / m.D;  // METHOD 5.5
  L[4] = ((2 / a) * (r.mu20 + r.mu02 + LD) - (l1 * l1 / a) * L00) / (2 * l1);
  L[5] = L[4] / std::sqrt(a) - l1 / (2 * std::pow(a, 1.5)) * L00;                   // METHOD 5.6
  const RowVector6d LI1 = 2 * m.mu11 * r.mu11 - m.mu02 * r.mu20 - m.mu20 * r.mu02;  // METHOD 5.7
  const RowVector6d LI2 = 8 * m.mu11 * r.mu11 + 2 * m.diff * dDiff;
  L[6] = (LI1 - out.value[6] * LI2) / m.I2;
  const RowVector6d LI3 = 2 * m.A3 * (r.mu30 - 3 * r.mu12) + 2 * m.B3 * (3 * r.mu21 - r.mu03);  // METHOD 5.8
  const RowVector6d LI4 = 2 * m.C3 * (r.mu30 + r.mu12) + 2 * m.D3 * (r.mu21 + r.mu03);
  L[7] = (LI3 - out.value[7] * LI4) / m.I4;
  L[8] = (LI3 - 5 * m.I3 / a * L00) / std::pow(a, 5);  // d(I / a^5) = (dI - 5 (I / a) da) / a^5
  L[9] = (LI4 - 5 * m.I4 / a * L00) / std::pow(a, 5);
}

// Row of a feature measured in a frame translated by c in the image plane, mapped to the probe
// frame: v' = v - [c]x w, so L = L' [I, -[c]x; 0, I].
RowVector6d toProbeFrame(const RowVector6d& shifted, const Eigen::Vector3d& c) {
  RowVector6d out = shifted;
  out.tail<3>() += -shifted.head<3>() * skew(c);
  return out;
}

}  // namespace

std::string_view featureName(Feature f) { return kNames[static_cast<int>(f)]; }

Feature parseFeature(std::string_view name) {
  for (int i = 0; i < kFeatureCount; ++i)
    if (kNames[i] == name) return kAllFeatures[i];
  std::string known;
  for (auto n : kNames) known += (known.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("unknown feature '" + std::string(name) + "' (known: " + known + ")");
}

void SectionFeatures::requireUsable(Feature f) const {
  const auto& reason = undefined_reason[static_cast<int>(f)];
  if (reason) throw FeatureUndefined(*reason);
}

namespace {

// Finite vertices can still overflow the moments (a vertex at 1e70 m: y^4 terms are inf) or make
// the area underflow: such a section gets an error, never inf/NaN features called usable.
void requireFiniteResult(const SectionFeatures& out) {
  for (int i = 0; i <= RawMoments::kMaxOrder; ++i)
    for (int j = 0; i + j <= RawMoments::kMaxOrder; ++j)
      if (!std::isfinite(out.moments.m[i][j]) || !std::isfinite(out.central.mu[i][j]))
        throw InvalidContour("contour: moment m" + std::to_string(i) + std::to_string(j) +
                             " is not finite (coordinates too large or area too small for double precision)");
  for (int k = 0; k < kFeatureCount; ++k) {
    if (!out.usable(kAllFeatures[k])) continue;
    if (!std::isfinite(out.value[k]) || (out.has_interaction && !out.interaction[k].allFinite()))
      throw InvalidContour("contour: feature " + std::string(featureName(kAllFeatures[k])) +
                           " is not finite (coordinates or normals out of double precision range)");
  }
}

}  // namespace

SectionFeatures computeSectionFeatures(const Contour& input) {
  const bool clockwise = validateContour(input) < 0.0;
  const Contour contour = clockwise ? counterClockwise(input) : input;
  const Eigen::Vector3d first = areaAndFirstMoments(contour.points);
  const double a = first[0];
  const Eigen::Vector2d centroid(first[1] / a, first[2] / a);

  // Everything is computed about the centroid (no cancellation), then shifted back.
  std::vector<Eigen::Vector2d> centred = contour.points;
  for (auto& p : centred) p -= centroid;
  const RawMoments centred_moments = polygonMoments(centred);
  SectionFeatures out;
  out.central = centralMoments(centred_moments);  // exact: the shifted frame's centroid is ~0
  out.moments = shiftedMoments(centred_moments, centroid);
  out.central.xg += centroid.x();
  out.central.yg += centroid.y();
  const MomentInvariants invariants(out.central);
  setValues(out, invariants, a);

  if (contour.hasNormals()) {
    const MomentInteraction L = momentInteraction(centred_moments, contourIntegrals(centred, contour.normals));
    CentralMoments local = out.central;
    local.xg -= centroid.x();
    local.yg -= centroid.y();
    setRows(out, invariants, a, centralRows(local, a, L), L(0, 0));
    const Eigen::Vector3d shift(centroid.x(), centroid.y(), 0.0);
    for (auto& row : out.interaction) row = toProbeFrame(row, shift);
    out.has_interaction = true;
  }
  requireFiniteResult(out);
  return out;
}

}  // namespace core
}  // namespace sonoservo
