#include <gtest/gtest.h>

#include "ellipse_fixture.hpp"
#include "sonoservo/core/feature_set.hpp"
#include "sonoservo/core/features.hpp"

namespace sonoservo {
namespace {

TEST(Features, EllipseClosedForms) {
  const test::Ellipse e{0.021, 0.034, 0.025, 0.01, 0.6};
  const SectionFeatures f = computeSectionFeatures(Contour{e.sample(4000, 0.1), {}});
  EXPECT_NEAR(f[Feature::Xg], e.cx, 1e-12);
  EXPECT_NEAR(f[Feature::Yg], e.cy, 1e-12);
  EXPECT_NEAR(f[Feature::Alpha], e.theta, 1e-12);
  EXPECT_NEAR(f[Feature::SqrtA], std::sqrt(std::numbers::pi * e.A * e.B), 1e-6 * 0.03);
  EXPECT_NEAR(f[Feature::L1], e.A, 2e-6 * e.A);  // l1 is the semi-major axis (METHOD 5.5)
  const double A2 = e.A * e.A, B2 = e.B * e.B;
  EXPECT_NEAR(f[Feature::Phi1], -A2 * B2 / ((A2 - B2) * (A2 - B2)), 1e-9);
  EXPECT_FALSE(f.usable(Feature::Phi2));  // centrally symmetric: phi2 = 0/0
}

TEST(Features, AlphaUsesTheMajorAxisBeyondFortyFiveDegrees) {
  // A plain arctan of the ratio would return the minor axis here (METHOD 5.3).
  const test::Ellipse e{0, 0, 0.02, 0.01, 1.2};
  EXPECT_NEAR(computeSectionFeatures(Contour{e.sample(800), {}})[Feature::Alpha], 1.2, 1e-12);
  const test::Ellipse f{0, 0, 0.02, 0.01, -1.3};
  EXPECT_NEAR(computeSectionFeatures(Contour{f.sample(800), {}})[Feature::Alpha], -1.3, 1e-12);
}

TEST(Features, ClockwiseContourGivesTheSameFeaturesAndPositiveArea) {
  const test::Ellipse e{0.01, 0.02, 0.02, 0.011, 0.3};
  const SectionFeatures ccw = computeSectionFeatures(Contour{e.sample(400), {}});
  const SectionFeatures cw = computeSectionFeatures(Contour{e.sample(400, 0, true), {}});
  EXPECT_GT(cw.moments.area(), 0.0);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(ccw.value[i], cw.value[i], 1e-12) << i;
}

TEST(Features, DiscHasUndefinedOrientation) {
  const test::Ellipse disc{0.01, 0.01, 0.02, 0.02, 0};
  const SectionFeatures f = computeSectionFeatures(Contour{disc.sample(400), {}});
  EXPECT_FALSE(f.usable(Feature::Alpha));
  EXPECT_THROW(f.requireUsable(Feature::Alpha), FeatureUndefined);
  EXPECT_TRUE(f.usable(Feature::SqrtA));
  const FeatureSet set = FeatureSet::fromNames({"xg", "yg", "alpha"});
  EXPECT_THROW(set.value({f}), FeatureUndefined);
}

TEST(FeatureSet, RejectsBadSelections) {
  EXPECT_THROW(FeatureSet::fromNames({"xg", "yg", "area"}), std::invalid_argument);
  EXPECT_THROW(FeatureSet::fromNames({"xg", "yg"}), std::invalid_argument);
  EXPECT_THROW(FeatureSet::fromNames({"xg", "yg", "xg"}), std::invalid_argument);
  EXPECT_THROW(FeatureSet::fromNames({"xg", "yg", "alpha", "sqrt_a", "l1", "phi1", "phi2"}), std::invalid_argument);
  try {
    parseFeature("area");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'area'"), std::string::npos);
  }
}

TEST(FeatureSet, WrapsAlphaErrorModuloPi) {
  const FeatureSet set = FeatureSet::fromNames({"xg", "alpha", "sqrt_a"});
  Eigen::VectorXd s(3), s_star(3);
  s << 0.1, 1.5, 0.02;
  s_star << 0.1, -1.5, 0.02;
  EXPECT_NEAR(set.error(s, s_star)[1], 3.0 - std::numbers::pi, 1e-15);
  EXPECT_NEAR(wrapHalfTurn(std::numbers::pi / 2), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(wrapHalfTurn(-std::numbers::pi / 2), std::numbers::pi / 2, 1e-15);
}

TEST(FeatureSet, StacksSectionsAndLabelsRows) {
  const test::Ellipse a{0.01, 0.02, 0.02, 0.011, 0.3}, b{-0.02, 0.01, 0.015, 0.01, -0.4};
  const FeatureSet set = FeatureSet::fromNames({"xg", "yg", "alpha", "sqrt_a", "l1"}, 2);
  const auto fa = computeSectionFeatures(Contour{a.sample(200), {}});
  const auto fb = computeSectionFeatures(Contour{b.sample(200), {}});
  const Eigen::VectorXd s = set.value({fa, fb});
  ASSERT_EQ(s.size(), 10);
  EXPECT_DOUBLE_EQ(s[5], fb[Feature::Xg]);
  EXPECT_EQ(set.labels()[7], "alpha[1]");
  EXPECT_THROW(set.value({fa}), std::invalid_argument);
}

// Found by fuzz_contour_features (fuzz/corpus/contour_features/regression_moment_overflow): finite
// vertices whose moments overflow gave inf/NaN features marked usable. Now a clear error.
TEST(Features, MomentsOutOfDoublePrecisionAreAnError) {
  const Contour huge{{{0.0, 0.0}, {1e-3, 0.0}, {0.0, 1e80}}, {}};
  try {
    computeSectionFeatures(huge);
    ADD_FAILURE() << "no error for moments that overflow";
  } catch (const InvalidContour& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
  // The same shape at a sane scale is fine.
  const SectionFeatures f = computeSectionFeatures(Contour{{{0.0, 0.0}, {1e-3, 0.0}, {0.0, 2e-3}}, {}});
  for (int k = 0; k < kFeatureCount; ++k)
    if (f.usable(kAllFeatures[k])) {  // braces: EXPECT_* expands to an if/else (-Wdangling-else)
      EXPECT_TRUE(std::isfinite(f.value[k])) << featureName(kAllFeatures[k]);
    }
}

}  // namespace
}  // namespace sonoservo
