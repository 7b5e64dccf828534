// The stamp-keyed pose cache: exact lookup, interpolation between neighbours (never beyond them),
// the bound on its size, and refusal of non-finite poses.
#include <gtest/gtest.h>

#include <cmath>

#include "sonoservo/pipeline/pose_cache.hpp"

namespace sonoservo::pipeline {
namespace {

Pose poseOf(double x, double angle_z) { return Pose::fromVector(Vector6d{x, 0.0, 0.0, 0.0, 0.0, angle_z}); }

TEST(PoseCache, FindsExactStampsOnly) {
  PoseCache cache(4);
  cache.add(100, poseOf(0.01, 0.1));
  cache.add(300, poseOf(0.03, 0.3));
  ASSERT_TRUE(cache.exact(100));
  EXPECT_DOUBLE_EQ(cache.exact(100)->translation.x(), 0.01);
  EXPECT_FALSE(cache.exact(200));
}

TEST(PoseCache, InterpolatesLinearlyInPositionAndGeodesicallyInRotation) {
  PoseCache cache(4);
  cache.add(300, poseOf(0.03, 0.3));  // out of order on purpose
  cache.add(100, poseOf(0.01, 0.1));
  const auto mid = cache.interpolated(250, 1000);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->translation.x(), 0.025, 1e-15);
  EXPECT_NEAR(mid->toVector()[5], 0.25, 1e-15);  // about one axis the geodesic is linear in the angle
  EXPECT_NEAR(rotationDistance(*mid, poseOf(0.025, 0.25)), 0.0, 1e-15);
}

TEST(PoseCache, NeverExtrapolatesNorBridgesLongGaps) {
  PoseCache cache(4);
  cache.add(100, poseOf(0.01, 0.1));
  cache.add(300, poseOf(0.03, 0.3));
  EXPECT_FALSE(cache.interpolated(50, 1000));   // older than every pose
  EXPECT_FALSE(cache.interpolated(301, 1000));  // newer than every pose
  EXPECT_FALSE(cache.interpolated(200, 150));   // the two poses are 200 ns apart
  EXPECT_TRUE(cache.interpolated(300, 0));      // an exact stamp needs no neighbour
}

TEST(PoseCache, KeepsTheNewestPosesUpToItsCapacity) {
  PoseCache cache(3);
  for (int k = 0; k < 10; ++k) cache.add(k * 10, poseOf(k * 1e-3, 0.0));
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_FALSE(cache.exact(60));
  EXPECT_TRUE(cache.exact(70));
  EXPECT_EQ(cache.newestStamp().value(), 90);
  EXPECT_THROW(PoseCache(0), std::invalid_argument);
}

TEST(PoseCache, RefusesNonFinitePoses) {
  PoseCache cache(3);
  Pose bad = poseOf(0.0, 0.0);
  bad.translation.y() = std::nan("");
  EXPECT_THROW(cache.add(1, bad), std::invalid_argument);
  EXPECT_EQ(cache.size(), 0u);
}

}  // namespace
}  // namespace sonoservo::pipeline
