// The model-free normal stage both drivers run: provisional normals while the estimator warms up,
// then normals at the vertices of the contour as delivered (the polygon s* comes from), close to
// the exact surface normals; one estimator per section id, bounded; bad data is a Fault, not a throw.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/pipeline/section_normals.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::pipeline {
namespace {

config::Scenario ellipsoid() {
  return config::loadScenarioFile(std::string(SONOSERVO_SCENARIO_DIR) + "/ellipsoid_curved_line.yaml");
}

Contour sectionAt(const config::Scenario& s, const Pose& pose) {
  phantom::SliceOptions options;
  options.points = s.servo.contour_points;
  return Contour{phantom::slice(s.world.phantom, pose, options).front().points, {}};
}

double worstAngleDeg(const config::Scenario& s, const Pose& pose, const Contour& c) {
  const auto exact = phantom::normalsAt(s.world.phantom, pose, c.points);
  double worst = 0;
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    const double cosine = std::abs(exact[k].normalized().dot(c.normals[k].normalized()));
    worst = std::max(worst, std::acos(std::min(1.0, cosine)) * 180.0 / std::numbers::pi);
  }
  return worst;
}

estimation::ModelFreeConfig curvedLine(int points) {
  auto c = estimation::ModelFreeConfig::defaultsFor(estimation::Method::CurvedLine);
  c.resampling.point_count = points;
  return c;
}

TEST(SectionNormals, WarmsUpThenGivesNormalsAtTheDeliveredVertices) {
  const config::Scenario s = ellipsoid();
  SectionNormals stage(curvedLine(s.servo.contour_points), 1);
  Pose pose = s.world.start_pose;
  const Twist excitation = (Twist() << -0.004, 0.0, -0.003, 0.02, -0.02, 0.0).finished();
  bool warmed = false, was_warming = false;
  for (int frame = 0; frame < 60; ++frame) {
    const Contour delivered = sectionAt(s, pose);
    const SectionEstimate e = stage.update(0, delivered, pose);
    ASSERT_TRUE(e.hasNormals()) << frame << ": " << e.reason;
    ASSERT_EQ(e.contour.points.size(), delivered.points.size());
    ASSERT_EQ(e.contour.normals.size(), delivered.points.size());
    for (std::size_t k = 0; k < delivered.points.size(); ++k) {
      ASSERT_EQ(e.contour.points[k], delivered.points[k]);
    }
    if (frame == 0) {
      EXPECT_TRUE(e.warmingUp());
    }
    was_warming = was_warming || e.warmingUp();
    if (!e.warmingUp()) {
      warmed = true;
      EXPECT_LT(worstAngleDeg(s, pose, e.contour), 5.0) << "frame " << frame;
    }
    pose = applyBodyTwist(pose, excitation, 0.04);
  }
  EXPECT_TRUE(was_warming);
  EXPECT_TRUE(warmed);
}

TEST(SectionNormals, SmoothPointsGivesTheResampledPolygon) {
  const config::Scenario s = ellipsoid();
  auto config = curvedLine(64);
  config.resampling.smooth_points = true;
  SectionNormals stage(config, 1);
  const SectionEstimate e = stage.update(0, sectionAt(s, s.world.start_pose), s.world.start_pose);
  ASSERT_TRUE(e.hasNormals()) << e.reason;
  EXPECT_EQ(e.contour.points.size(), 64u);
  EXPECT_EQ(e.contour.normals.size(), 64u);
}

TEST(SectionNormals, BadDataIsAFaultNotAThrow) {
  const config::Scenario s = ellipsoid();
  SectionNormals stage(curvedLine(s.servo.contour_points), 2);
  const Contour good = sectionAt(s, s.world.start_pose);
  const SectionEstimate beyond = stage.update(2, good, s.world.start_pose);  // ids 0 and 1 only
  EXPECT_FALSE(beyond.hasNormals());
  EXPECT_NE(beyond.reason.find("section id 2"), std::string::npos) << beyond.reason;
  Contour nan = good;
  nan.points[3].x() = std::nan("");
  const SectionEstimate bad = stage.update(0, nan, s.world.start_pose);
  EXPECT_FALSE(bad.hasNormals());
  EXPECT_TRUE(bad.contour.points.empty());
  EXPECT_FALSE(bad.reason.empty());
  EXPECT_THROW(SectionNormals(curvedLine(s.servo.contour_points), 0), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::pipeline
