// The estimator's excitation gate (UpdateGate, estimator key update_min_motion): after the SLS
// start-up a frame updates the estimator only once the probe has moved min_motion since the last
// update; the frames in between re-evaluate the normals from the current estimate.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "ellipsoid_section.hpp"
#include "sonoservo/estimation/model_free_normals.hpp"

namespace sonoservo::estimation {
namespace {

using testing::Ellipsoid;

constexpr double kGateFramePeriod = 0.04;  // s, one frame

double gatedMedianErrorDeg(const ModelFreeResult& result, const Ellipsoid& ellipsoid, const Pose& pose) {
  std::vector<double> errors;
  for (std::size_t i = 0; i < result.points.size(); ++i)
    errors.push_back(testing::angleBetween(result.normals[i], ellipsoid.normalAt(pose, result.points[i])) * 180 / M_PI);
  return testing::quantile(errors, 0.5);
}

ModelFreeConfig gated(double min_motion) {
  ModelFreeConfig config = ModelFreeConfig::defaultsFor(Method::CurvedLine);
  config.gate.min_motion = min_motion;
  return config;
}

// The crossing twist moves the probe 0.092 mm + length_scale * 1.5 mrad = 0.107 mm per frame.
double motionPerFrame() {
  const Pose start = testing::ellipsoidStartPose();
  const Pose next = applyBodyTwist(start, testing::ellipsoidCrossingTwist(), kGateFramePeriod);
  return positionDistance(start, next) + 0.01 * rotationDistance(start, next);
}

TEST(UpdateGate, OffByDefaultEveryFrameUpdates) {
  EXPECT_EQ(ModelFreeConfig{}.gate.min_motion, 0.0);
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline;
  Pose pose = testing::ellipsoidStartPose();
  for (int k = 0; k < 40; ++k) {
    pipeline.update(ellipsoid.section(pose, 517), pose);
    EXPECT_EQ(pipeline.estimator().framesUsed(), k + 1);
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist() / 100.0, kGateFramePeriod);  // nearly still
  }
}

TEST(UpdateGate, SkipsUpdatesUntilTheProbeHasMovedThenUpdates) {
  const double step = motionPerFrame();
  ASSERT_NEAR(step, 1.07e-4, 0.02e-4);
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline(gated(2.5 * step));  // every third frame updates
  Pose pose = testing::ellipsoidStartPose();
  const int n_ls = pipeline.config().estimator.n_ls;
  // The start-up is never gated: n_ls frames, n_ls updates.
  for (int k = 0; k < n_ls; ++k) {
    pipeline.update(ellipsoid.section(pose, 517), pose);
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), kGateFramePeriod);
  }
  ASSERT_EQ(pipeline.estimator().framesUsed(), n_ls);
  // Then frame n_ls + 2 (0.32 mm from the last update, frame n_ls - 1) updates, the two before do not.
  std::vector<long> used;
  for (int k = 0; k < 9; ++k) {
    const Eigen::VectorXd before = pipeline.estimator().parameterVector(11);
    const ModelFreeResult r = pipeline.update(ellipsoid.section(pose, 517), pose);
    ASSERT_TRUE(r.status.usable()) << r.status.reason;
    used.push_back(pipeline.estimator().framesUsed());
    const bool updated = used.back() > (used.size() > 1 ? used[used.size() - 2] : n_ls);
    EXPECT_EQ(updated, pipeline.estimator().parameterVector(11) != before) << "frame " << k;
    // Skipped or not, the normals are those of this frame's contour, not a stale copy.
    EXPECT_LT(gatedMedianErrorDeg(r, ellipsoid, pose), 0.1) << "frame " << k;
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), kGateFramePeriod);
  }
  EXPECT_EQ(used,
            (std::vector<long>{n_ls, n_ls, n_ls + 1, n_ls + 1, n_ls + 1, n_ls + 2, n_ls + 2, n_ls + 2, n_ls + 3}));
}

TEST(UpdateGate, AStillProbeNeverUpdatesAndKeepsItsNormals) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline(gated(1e-4));
  Pose pose = testing::ellipsoidStartPose();
  for (int k = 0; k < 40; ++k) {
    pipeline.update(ellipsoid.section(pose, 517), pose);
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), kGateFramePeriod);
  }
  ModelFreeResult r = pipeline.update(ellipsoid.section(pose, 517), pose);  // may update: moved since the last
  const long used = pipeline.estimator().framesUsed();
  for (int k = 0; k < 200; ++k) r = pipeline.update(ellipsoid.section(pose, 517), pose);
  EXPECT_EQ(pipeline.estimator().framesUsed(), used);
  EXPECT_LT(gatedMedianErrorDeg(r, ellipsoid, pose), 0.1);
  EXPECT_NE(r.status.reason.find("no excitation"), std::string::npos) << r.status.reason;  // still reported
}

// What the gate is for: a probe creeping near its target (1/20 of the crossing speed, 5 um per
// frame) sees contours with 0.05 mm of segmentation noise. Updating every frame fits the noise;
// updating every 0.1 mm of motion keeps the estimate of the start-up.
double creepingError(double min_motion) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline(gated(min_motion));
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 5e-5);
  auto noisy = [&](Contour c) {
    for (auto& p : c.points) p += Eigen::Vector2d(noise(random), noise(random));
    return c;
  };
  Pose pose = testing::ellipsoidStartPose();
  for (int k = 0; k < 60; ++k) {  // the start-up at crossing speed (the open loop)
    pipeline.update(noisy(ellipsoid.section(pose, 517)), pose);
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), kGateFramePeriod);
  }
  std::vector<double> errors;
  for (int k = 0; k < 600; ++k) {
    const ModelFreeResult r = pipeline.update(noisy(ellipsoid.section(pose, 517)), pose);
    if (k >= 400) errors.push_back(gatedMedianErrorDeg(r, ellipsoid, pose));
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist() / 20.0, kGateFramePeriod);
  }
  return testing::quantile(errors, 0.5);
}

TEST(UpdateGate, KeepsTheNormalsOfACreepingProbeOnNoisyContours) {
  const double every_frame = creepingError(0.0);
  const double gated_error = creepingError(1e-4);
  std::cout << "median normal error, last 200 of 600 creeping frames: every frame " << every_frame << " deg, gated "
            << gated_error << " deg\n";
  EXPECT_GT(every_frame, 3.0 * gated_error);
}

TEST(UpdateGate, ValidationNamesTheSetting) {
  for (double bad : {-1e-4, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      ModelFreeNormals pipeline(gated(bad));
      ADD_FAILURE() << "accepted min_motion " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("min_motion"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sonoservo::estimation
