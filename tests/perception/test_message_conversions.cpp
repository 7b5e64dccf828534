// The graph's stamp rules on stamps from outside: differences of int32 seconds far apart, stamps in
// the future, out-of-range nanoseconds; and pose messages that are not finite or not unit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sonoservo/graph/message_conversions.hpp"

namespace sonoservo::graph {
namespace {

bi::Time_ stamp(std::int32_t sec, std::uint32_t nanosec) {
  bi::Time_ t;
  t.sec(sec);
  t.nanosec(nanosec);
  return t;
}

bi::Time_ shifted(double seconds) {
  return toTimeMsg(WallClock::now() +
                   std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(seconds)));
}

TEST(StampRules, SecondsBetweenWidensBeforeSubtracting) {
  const auto lo = stamp(std::numeric_limits<std::int32_t>::min(), 0);
  const auto hi = stamp(std::numeric_limits<std::int32_t>::max(), 999'999'999);
  // 2^32 - 1 s + 0.999999999 s: an int32 difference would overflow (and is undefined behaviour).
  EXPECT_DOUBLE_EQ(secondsBetween(lo, hi), 4294967295.0 + 0.999999999);
  EXPECT_DOUBLE_EQ(secondsBetween(hi, lo), -(4294967295.0 + 0.999999999));
  EXPECT_NEAR(secondsBetween(stamp(10, 900'000'000), stamp(11, 100'000'000)), 0.2, 1e-12);
}

TEST(StampRules, FreshStampsPassStaleAndFutureOnesAreNamed) {
  EXPECT_FALSE(stampProblem(shifted(-0.01), 0.5, 0.05));
  EXPECT_FALSE(stampProblem(shifted(0.01), 0.5, 0.05));  // within the clock-skew allowance
  const auto stale = stampProblem(shifted(-2.0), 0.5, 0.05);
  ASSERT_TRUE(stale);
  EXPECT_NE(stale->find("stale"), std::string::npos) << *stale;
  const auto future = stampProblem(shifted(1.0), 0.5, 0.05);
  ASSERT_TRUE(future);
  EXPECT_NE(future->find("future"), std::string::npos) << *future;
  // Far future (the int32 end of time) and far past (the epoch) are refused, not overflowed.
  EXPECT_TRUE(stampProblem(stamp(std::numeric_limits<std::int32_t>::max(), 0), 0.5, 0.05));
  EXPECT_TRUE(stampProblem(stamp(std::numeric_limits<std::int32_t>::min(), 0), 0.5, 0.05));
  const auto malformed = stampProblem(stamp(shifted(0).sec(), 1'000'000'000u), 0.5, 0.05);
  ASSERT_TRUE(malformed);
  EXPECT_NE(malformed->find("nanosec"), std::string::npos) << *malformed;
}

TEST(PoseMessages, NonFiniteAndNonUnitPosesAreRefused) {
  gm::Pose_ good = toPoseMsg(Pose{});
  EXPECT_NO_THROW(fromPoseMsg(good));
  gm::Pose_ nan = good;
  nan.position().y(std::nan(""));
  EXPECT_THROW(fromPoseMsg(nan), std::invalid_argument);
  gm::Pose_ infinite = good;
  infinite.orientation().w(std::numeric_limits<double>::infinity());
  EXPECT_THROW(fromPoseMsg(infinite), std::invalid_argument);
  gm::Pose_ scaled = good;
  scaled.orientation().w(2.0);
  EXPECT_THROW(fromPoseMsg(scaled), std::invalid_argument);
  gm::Pose_ zero = good;
  zero.orientation().w(0.0);
  EXPECT_THROW(fromPoseMsg(zero), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::graph
