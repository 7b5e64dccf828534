// Six moment features (xg, yg, alpha, sqrt_a, l1, phi2) are only locally unique on an asymmetric
// union: the map pose -> s has folds, surfaces where det L = 0 (METHOD 6: no global guarantee).
// These two cases come from `model_free_union_batch --cases 6 --seed 31` (cases 2 and 3, model
// normals) and pin down why those runs miss the target pose: the features, rows and slicer are
// smooth there; the loop meets a fold of a smooth map.
#include <gtest/gtest.h>

#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo {
namespace {

const FeatureSet kSixFeatures = FeatureSet::fromNames({"xg", "yg", "alpha", "sqrt_a", "l1", "phi2"});

Pose foldPose(double x, double y, double z, double a, double b, double c) {
  return Pose::fromVector(Vector6d((Vector6d() << x, y, z, a, b, c).finished()));
}

SectionFeatures featuresAt(const phantom::Phantom& phantom, const Pose& pose, int points) {
  return computeSectionFeatures(phantom::slice(phantom, pose, {.points = points}).front());
}

// Position linear, rotation along the geodesic: a path between two poses.
Pose between(const Pose& a, const Pose& b, double t) {
  Pose p;
  p.translation = a.translation + t * (b.translation - a.translation);
  p.rotation = a.rotation * rotationFromVector(t * rotationToVector(a.rotation.transpose() * b.rotation));
  return p;
}

// Seed 31, case 2: ellipsoid body with an ellipsoidal and a spherical lobe.
phantom::Phantom case2Phantom() {
  phantom::Phantom p;
  p.add(phantom::makeEllipsoid({0.00943172, 0.0152583, 0.0339303}, foldPose(0, 0, 0, -0.256152, 0.281222, 0)));
  p.add(phantom::makeEllipsoid({0.00788894, 0.00547197, 0.0125942},
                               foldPose(-0.00375773, 0.0101865, -0.00062498, 0.41096, 0.20327, 1.29473)));
  p.add(phantom::makeSphere(0.00800981, foldPose(0.000291333, -0.0133407, 0.00100961, 0, 0, 0)));
  return p;
}

// Seed 31, case 3: ellipsoid body with two spherical lobes.
phantom::Phantom case3Phantom() {
  phantom::Phantom p;
  p.add(phantom::makeEllipsoid({0.0108588, 0.0163338, 0.0331943}, foldPose(0, 0, 0, 0.248968, -0.349617, 0)));
  p.add(phantom::makeSphere(0.00765345, foldPose(0.000761737, 0.0133169, 0.00206163, 0, 0, 0)));
  p.add(phantom::makeSphere(0.00823042, foldPose(-0.000930226, -0.0126157, 0.000612174, 0, 0, 0)));
  return p;
}

TEST(SixFeatureFolds, TwoPosesOnEitherSideOfAFoldShowTheSameSection) {
  // Target 1 of case 2 and the pose the model-normal loop reached instead (1.05 mm, 0.030 rad away).
  const phantom::Phantom phantom = case2Phantom();
  const Pose target = foldPose(-0.00143528, 0.00197663, -0.000963275, -0.0618196, -0.0660564, 0.00934807);
  const Pose reached = foldPose(-0.0011946401417569944, 0.0020469898710986168, 5.500506131237629e-05,
                                -0.0891478872119304, -0.0679684367919495, -0.0027510496029187564);
  ASSERT_GT(positionDistance(target, reached), 1e-3);
  ASSERT_GT(rotationDistance(target, reached), 0.02);

  const SectionFeatures at_target = featuresAt(phantom, target, 400), at_reached = featuresAt(phantom, reached, 400);
  const Eigen::VectorXd difference =
      kSixFeatures.error(kSixFeatures.value({at_reached}), kSixFeatures.value({at_target}));
  EXPECT_LT(difference.head<2>().cwiseAbs().maxCoeff(), 1e-9);      // xg, yg (m)
  EXPECT_LT(std::abs(difference[2]), 1e-8);                         // alpha (rad)
  EXPECT_LT(difference.segment<2>(3).cwiseAbs().maxCoeff(), 1e-9);  // sqrt_a, l1 (m)
  EXPECT_LT(std::abs(difference[5]), 2e-7);                         // phi2, about 21.6 here

  // Not a flat valley: half-way, phi2 differs by 0.04; and det L changes sign on the way (a fold).
  const SectionFeatures half_way = featuresAt(phantom, between(target, reached, 0.5), 400);
  EXPECT_GT(std::abs(half_way[Feature::Phi2] - at_target[Feature::Phi2]), 0.03);
  const double det_target = kSixFeatures.interaction({at_target}).determinant();
  const double det_reached = kSixFeatures.interaction({at_reached}).determinant();
  EXPECT_LT(det_target * det_reached, 0.0) << det_target << " " << det_reached;
}

TEST(SixFeatureFolds, TheStallOfCase3IsAFoldOfSmoothFeatures) {
  // A pose where the model-normal loop of case 3 chatters for 2500 frames, and its (normalised)
  // command there: the probe crosses det L = 0 back and forth along this twist.
  const phantom::Phantom phantom = case3Phantom();
  const Pose stall = foldPose(-0.0025222103950844278, 0.0005620148017142822, 0.003372607833464266, 0.16506779396423482,
                              0.025091045383520458, 0.032302293657908744);
  const Twist direction =
      (Twist() << -0.000298787, 0.000357553, 0.00142065, -0.110328, 0.0243121, -0.0184994).finished();
  constexpr int kPoints = 3200;  // rows against finite differences to O(1/L^2) ~ 1e-3
  const double h = 1e-6;
  std::vector<double> det, phi2;
  for (const double t : {0.0, 0.05, 0.1}) {
    const Pose pose = applyBodyTwist(stall, direction, t);
    const SectionFeatures f = featuresAt(phantom, pose, kPoints);
    det.push_back(kSixFeatures.interaction({f}).determinant());
    phi2.push_back(f[Feature::Phi2]);
    if (t == 0.05) continue;  // on the fold itself every out-of-plane derivative is near zero
    const Eigen::VectorXd predicted = kSixFeatures.interaction({f}) * direction;
    const Eigen::VectorXd plus = kSixFeatures.value({featuresAt(phantom, applyBodyTwist(pose, direction, h), kPoints)});
    const Eigen::VectorXd minus =
        kSixFeatures.value({featuresAt(phantom, applyBodyTwist(pose, direction, -h), kPoints)});
    for (int i = 3; i < 6; ++i) {  // sqrt_a, l1, phi2: the rows whose 3x3 block decides det L
      const double measured = (plus[i] - minus[i]) / (2 * h);
      EXPECT_NEAR(measured, predicted[i], 1e-2 * std::abs(predicted[i])) << "t " << t << " row " << i;
    }
  }
  EXPECT_GT(det[0], 0.0);
  EXPECT_LT(det[2], 0.0);
  // phi2 has a smooth maximum on the fold, about 0.92 below the target's phi2 (18.0014).
  EXPECT_GT(phi2[1], phi2[0]);
  EXPECT_GT(phi2[1], phi2[2]);
  EXPECT_LT(phi2[1], 18.0014 - 0.8);
}

}  // namespace
}  // namespace sonoservo
