// The closed-form sphere results of thesis section 3.7 (METHOD 8.1) as oracles for the exact
// interaction matrix: a sphere of radius R0 centred at (tx, ty, tz) in the probe frame.
#include <gtest/gtest.h>

#include <numbers>

#include "sonoservo/core/features.hpp"
#include "sonoservo/core/moment_interaction.hpp"

namespace sonoservo {
namespace {

Contour sphereSection(double R0, const Eigen::Vector3d& t, int n) {
  const double r = std::sqrt(R0 * R0 - t.z() * t.z());
  Contour c;
  for (int k = 0; k < n; ++k) {
    const double th = 2 * std::numbers::pi * k / n;
    const Eigen::Vector2d p(t.x() + r * std::cos(th), t.y() + r * std::sin(th));
    c.points.push_back(p);
    c.normals.emplace_back(p.x() - t.x(), p.y() - t.y(), -t.z());  // (3.40): ∝ P - centre
  }
  return c;
}

double rel(const RowVector6d& a, const RowVector6d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(SphereClosedForm, AreaAndCentroidRows) {
  const double R0 = 0.02;
  const Eigen::Vector3d t(0.013, -0.007, 0.008);
  const SectionFeatures f = computeSectionFeatures(sphereSection(R0, t, 4000));
  const double xg = t.x(), yg = t.y(), tz = t.z(), pi = std::numbers::pi;
  RowVector6d La, Lxg, Lyg;
  La << 0, 0, 1, yg, -xg, 0;
  La *= 2 * pi * tz;  // (3.52)
  Lxg << -1, 0, 0, 0, -tz, yg;
  Lyg << 0, -1, 0, tz, 0, -xg;
  const MomentInteraction Lm = momentInteraction(counterClockwise(sphereSection(R0, t, 4000)));
  // 4000-point inscribed polygon: the area deficit is ~ (2 pi / n)^2 / 6 relative.
  EXPECT_LT(rel(Lm(0, 0), La), 5e-6);
  EXPECT_LT(rel(f.row(Feature::Xg), Lxg), 5e-6);
  EXPECT_LT(rel(f.row(Feature::Yg), Lyg), 5e-6);
  // sqrt(a): L = L_a / (2 sqrt a).
  EXPECT_LT(rel(f.row(Feature::SqrtA), La / (2 * std::sqrt(f.moments.area()))), 5e-6);
}

TEST(SphereClosedForm, VzEntriesOfEveryMoment) {
  // (3.47): m_vz = (pi tz / a) [ (i+j+2) m_ij - i tx m_(i-1,j) - j ty m_(i,j-1) ]
  const double R0 = 0.02;
  const Eigen::Vector3d t(0.009, 0.004, -0.011);
  const Contour c = sphereSection(R0, t, 2000);
  const RawMoments m = polygonMoments(c.points);
  const MomentInteraction L = momentInteraction(c);
  const double a = std::numbers::pi * (R0 * R0 - t.z() * t.z());
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; i + j <= 3; ++j) {
      const double expected =
          std::numbers::pi * t.z() / a * ((i + j + 2) * m(i, j) - i * t.x() * m(i - 1, j) - j * t.y() * m(i, j - 1));
      // 2000-point polygon: O(n^-2) discretisation, about 1.5e-6 relative.
      EXPECT_NEAR(L(i, j)[2], expected, 1e-5 * std::abs(expected) + 1e-16) << i << j;
    }
}

TEST(SphereClosedForm, RowsAreInvariantToNormalScaleAndSign) {
  const Eigen::Vector3d t(0.013, -0.007, 0.008);
  Contour c = sphereSection(0.02, t, 400);
  const SectionFeatures f1 = computeSectionFeatures(c);
  for (std::size_t k = 0; k < c.normals.size(); ++k) c.normals[k] *= (k % 2 ? -3.0 : 0.25);
  const SectionFeatures f2 = computeSectionFeatures(c);
  for (int i : {0, 1, 3})
    EXPECT_LT((f1.interaction[i] - f2.interaction[i]).norm(), 1e-12 * (1 + f1.interaction[i].norm()));
}

}  // namespace
}  // namespace sonoservo
