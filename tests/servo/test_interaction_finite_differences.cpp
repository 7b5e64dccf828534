// Every feature's interaction row (METHOD 3-5) against central finite differences of re-sliced
// phantoms, for all 6 DOF at random poses: the acceptance test of the exact interaction matrix.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>

#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo {
namespace {

using phantom::Phantom;

struct Case {
  std::string name;
  std::function<Phantom()> make;
  std::vector<Feature> features;
};

Pose poseOf(double x, double y, double z, double a, double b, double c) {
  return Pose::fromVector(Vector6d((Vector6d() << x, y, z, a, b, c).finished()));
}

// Finite-difference row of every feature: slice at the pose displaced by +-d along DOF j
// (METHOD 1.4: "a displacement d along DOF j" = unit twist e_j applied for time d), sampling
// about a fixed point so that the sampling itself does not jump between the two slices.
RowVector6d finiteDifferenceRow(const Phantom& ph, const Pose& pose, Feature f,
                                const std::optional<Eigen::Vector2d>& centre, int points, double d) {
  RowVector6d row;
  phantom::SliceOptions options;
  options.points = points;
  options.polar_centre = centre;
  for (int j = 0; j < 6; ++j) {
    Twist e = Twist::Zero();
    e[j] = 1.0;
    const auto plus =
        computeSectionFeatures(Contour{phantom::slice(ph, applyBodyTwist(pose, e, d), options)[0].points, {}});
    const auto minus =
        computeSectionFeatures(Contour{phantom::slice(ph, applyBodyTwist(pose, e, -d), options)[0].points, {}});
    double diff = plus[f] - minus[f];
    if (f == Feature::Alpha) diff = wrapHalfTurn(diff);
    row[j] = diff / (2 * d);
  }
  return row;
}

double relativeError(const RowVector6d& analytic, const RowVector6d& fd) {
  return (analytic - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
}

// `fixed_centre`: sample every re-slice about the unperturbed section's centroid; otherwise each
// slice is sampled as `sonoservo inspect` does (about its own centroid, from its +X ray).
void checkRandomPoses(const Case& c, int poses, double tolerance, unsigned seed, bool fixed_centre, int points = 1000) {
  const Phantom ph = c.make();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-0.004, 0.004), angle(-0.5, 0.5);
  int checked = 0;
  double worst = 0;
  for (int attempt = 0; checked < poses && attempt < 50 * poses; ++attempt) {
    const Pose pose = poseOf(offset(rng), offset(rng), offset(rng), angle(rng), angle(rng), angle(rng));
    std::vector<Contour> sections;
    try {
      sections = phantom::slice(ph, pose, {points, std::nullopt});
    } catch (const phantom::NoSection&) {
      continue;
    }
    const SectionFeatures analytic = computeSectionFeatures(sections[0]);
    bool all_usable = true;
    for (Feature f : c.features) all_usable = all_usable && analytic.usable(f);
    if (!all_usable) continue;
    std::optional<Eigen::Vector2d> centre;
    if (fixed_centre) centre = Eigen::Vector2d(analytic[Feature::Xg], analytic[Feature::Yg]);
    const SectionFeatures at_pose = computeSectionFeatures(phantom::slice(ph, pose, {points, centre})[0]);
    for (Feature f : c.features) {
      const RowVector6d fd = finiteDifferenceRow(ph, pose, f, centre, points, 1e-5);
      const double error = relativeError(at_pose.row(f), fd);
      worst = std::max(worst, error);
      EXPECT_LT(error, tolerance) << c.name << " feature " << featureName(f) << " pose " << pose.toVector().transpose()
                                  << "\nanalytic " << at_pose.row(f) << "\nfd       " << fd;
    }
    ++checked;
  }
  EXPECT_EQ(checked, poses) << c.name << ": not enough usable random poses";
  // The figure docs/method.md quotes (Notes on the spec and the thesis: "measured worst relative error").
  std::cout << c.name << (fixed_centre ? " (fixed centre)" : " (as inspect)") << ": worst relative error " << worst
            << " (bound " << tolerance << ")\n";
}

const std::vector<Feature> kSymmetric = {Feature::Xg, Feature::Yg,          Feature::Alpha, Feature::SqrtA,
                                         Feature::L1, Feature::L1OverSqrtA, Feature::Phi1};
const std::vector<Feature> kAll = {Feature::Xg, Feature::Yg,          Feature::Alpha, Feature::SqrtA,
                                   Feature::L1, Feature::L1OverSqrtA, Feature::Phi1,  Feature::Phi2};

Phantom ellipsoid() {
  Phantom p;
  p.add(phantom::makeEllipsoid({0.01, 0.025, 0.04}, poseOf(0.001, -0.002, 0.0005, 0.2, -0.1, 0.3)));
  return p;
}
Phantom sphere() {
  Phantom p;
  p.add(phantom::makeSphere(0.02, poseOf(0.002, 0.001, -0.003, 0, 0, 0)));
  return p;
}
Phantom cylinder() {
  Phantom p;
  p.add(phantom::makeCylinder(0.012, 0.05, poseOf(0, 0, 0, 0.9, 0.3, 0)));
  return p;
}
// Asymmetric union: an ellipsoid with an off-centre sphere bulging out of one side.
Phantom asymmetricUnion() {
  Phantom p;
  p.add(phantom::makeEllipsoid({0.012, 0.02, 0.03}, poseOf(0, 0, 0, 0.1, 0.2, 0)));
  p.add(phantom::makeSphere(0.009, poseOf(0.009, 0.008, 0.002, 0, 0, 0)));
  return p;
}

class InteractionFiniteDifferences : public ::testing::TestWithParam<bool> {};

// Bounds: 2x the worst relative error measured over the seeded poses (docs/method.md "Notes": ellipsoid
// 5.84e-4, sphere 1.35e-7, cylinder 8.43e-5 in both samplings, measured 2026-12-16).
TEST_P(InteractionFiniteDifferences, Ellipsoid) {
  checkRandomPoses({"ellipsoid", ellipsoid, kSymmetric}, 4, 1.2e-3, 1, GetParam());
}
TEST_P(InteractionFiniteDifferences, Sphere) {
  checkRandomPoses({"sphere", sphere, {Feature::Xg, Feature::Yg, Feature::SqrtA}}, 4, 3e-7, 2, GetParam());
}
TEST_P(InteractionFiniteDifferences, Cylinder) {
  checkRandomPoses({"cylinder", cylinder, kSymmetric}, 4, 1.7e-4, 3, GetParam());
}
TEST_P(InteractionFiniteDifferences, AsymmetricUnion) {
  // With a fixed sampling centre, in-plane motion slides the samples past the union's corners,
  // and the polygon's O(kappa h^3) chord error near a corner depends on that phase: the finite
  // differences then carry up to 2.8e-3 of discretisation (measured 2.80e-3), the analytic rows do
  // not. Sampled as the slicer does by default (about the section's own centroid): 1.85e-3.
  checkRandomPoses({"union", asymmetricUnion, kAll}, 4, GetParam() ? 3.5e-3 : 2e-3, 4, GetParam());
}

TEST_P(InteractionFiniteDifferences, AsymmetricUnionNormalisedThirdOrderInvariants) {
  // I3 / a^5 and I4 / a^5: their vz entries are small beside the others, so the polygon's
  // discretisation shows more than in phi2 (a ratio in which it cancels): at 1000 points the worst
  // relative error is 7.9e-3, at 4000 points 6.4e-4 (the O(h^2) of the polygon, not the rows; bound
  // 2x the measured at 4000).
  // phi2 too: its usability selects the poses (near-symmetric sections, where these rows vanish, are not tested).
  checkRandomPoses({"union", asymmetricUnion, {Feature::Phi2, Feature::I3OverA5, Feature::I4OverA5}}, 4, 1.3e-3, 4,
                   GetParam(), 4000);
}

INSTANTIATE_TEST_SUITE_P(Sampling, InteractionFiniteDifferences, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "FixedCentre" : "AsInspect"; });

}  // namespace
}  // namespace sonoservo
