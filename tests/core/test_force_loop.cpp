// Hybrid force/vision control (METHOD 10.4): the vision law without the force axis, and the force
// loop's phases (approach, tracking with its bound and priority switching, retraction, rest) and
// its answers to bad readings.
#include "sonoservo/core/force_loop.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include "sonoservo/core/control_law.hpp"

namespace sonoservo {
namespace {

Vector6d pressing(double newtons, int axis = 1) {
  Vector6d reading = Vector6d::Zero();
  reading[axis] = -newtons;  // the body pushes the probe back along -axis
  return reading;
}

TEST(ControlLawExcludedAxis, VisionSolvesTheOtherFiveAndLeavesTheAxisAtZero) {
  Eigen::MatrixXd L(5, 6);
  L << 1, 0.2, 0.1, 0, 0.3, 0.1,  //
      0.1, 1, 0, 0.2, 0, 0.4,     //
      0, 0.3, 0.2, 1, 0.1, 0,     //
      0.2, 0.1, 1, 0, 0.5, 0.2,   //
      0, 0.4, 0.1, 0.3, 1, 0.6;
  Eigen::VectorXd e(5);
  e << 0.01, -0.02, 0.005, 0.003, -0.001;
  ControlLawParameters p;
  p.gain = 0.5;
  p.excluded_axis = 1;
  const ControlCommand c = ControlLaw(p).compute(L, e);
  ASSERT_EQ(c.status, ControlStatus::Ok) << c.reason;
  EXPECT_EQ(c.velocity[1], 0.0);
  // The five others: -lambda L5^-1 e, L5 = L without column 1 (square here).
  Eigen::MatrixXd L5(5, 5);
  L5 << L.col(0), L.col(2), L.col(3), L.col(4), L.col(5);
  const Eigen::VectorXd expected = -0.5 * L5.colPivHouseholderQr().solve(e);
  const Eigen::VectorXd got =
      (Eigen::VectorXd(5) << c.velocity[0], c.velocity[2], c.velocity[3], c.velocity[4], c.velocity[5]).finished();
  EXPECT_LT((got - expected).norm(), 1e-14 * expected.norm());
  // Six features: least squares over five columns, still no fault for the missing sixth column.
  Eigen::MatrixXd L6(6, 6);
  L6 << L, Eigen::RowVectorXd::LinSpaced(6, 0.1, 0.6);
  Eigen::VectorXd e6(6);
  e6 << e, 0.002;
  const ControlCommand c6 = ControlLaw(p).compute(L6, e6);
  ASSERT_EQ(c6.status, ControlStatus::Ok) << c6.reason;
  EXPECT_EQ(c6.velocity[1], 0.0);
  p.excluded_axis = 6;
  EXPECT_THROW(ControlLaw{p}, std::invalid_argument);
}

// A feature only the excluded axis moves (yg under vy force control, seen square-on: its row is
// (0, -1, 0, 0, 0, 0)) is the force loop's: its row and error are left out, the other rows are
// solved as if it were absent. Kept, L over five columns would be rank-deficient (a fault here, large
// rotations from the force loop's motion of yg nearby).
TEST(ControlLawExcludedAxis, FeaturesOnlyTheExcludedAxisMovesAreLeftToTheOtherLoop) {
  Eigen::MatrixXd L(5, 6);
  L << -1, 0, -0.047, -0.002, 0, 0.043,  // xg
      0, -1, 0, 0, 0, 0,                 // yg: vy only
      0, 0, 0, 0.056, 0, -1,             // alpha
      0, 0, 0.2, 0, 0.0007, 0,           // sqrt_a
      0, 0, 0, 0.3, 0.04, 0;             // l1
  Eigen::VectorXd e(5);
  e << 0.001, 5e-6, 0.002, -1e-4, 2e-4;
  ControlLawParameters p;
  p.excluded_axis = 1;
  const ControlCommand c = ControlLaw(p).compute(L, e);
  ASSERT_EQ(c.status, ControlStatus::Ok) << c.reason;
  Eigen::MatrixXd without(4, 6);
  without << L.row(0), L.row(2), L.row(3), L.row(4);
  const Eigen::VectorXd e4 = (Eigen::VectorXd(4) << e[0], e[2], e[3], e[4]).finished();
  const ControlCommand expected = ControlLaw(p).compute(without, e4);
  ASSERT_EQ(expected.status, ControlStatus::Ok) << expected.reason;
  EXPECT_LT((c.velocity - expected.velocity).norm(), 1e-15);
  // Just above the ratio the row stays (and the system is square again).
  L(1, 2) = 0.011;
  const ControlCommand kept = ControlLaw(p).compute(L, e);
  ASSERT_EQ(kept.status, ControlStatus::Ok) << kept.reason;
  EXPECT_GT((kept.velocity - expected.velocity).norm(), 1e-6);
  // Only the excluded axis's features: nothing for vision to do.
  const ControlCommand none = ControlLaw(p).compute(L.row(1).cwiseProduct(Eigen::RowVectorXd::Unit(6, 1)), e.head(1));
  EXPECT_EQ(none.status, ControlStatus::Fault);
  EXPECT_NE(none.reason.find("no feature left to vision"), std::string::npos) << none.reason;
  p.excluded_row_ratio = 1.0;
  EXPECT_THROW(ControlLaw{p}, std::invalid_argument);
}

TEST(ForceLoop, ApproachesThenTracksTheDesiredForce) {
  ForceLoopParameters p;
  p.desired = 2.0;
  p.gain = 0.01;
  ForceLoop loop(p);
  Twist vision;
  vision << 0.001, 0.5, -0.002, 0.01, 0.02, -0.03;  // its vy is not vision's to set
  ForceStep s = loop.step(vision, pressing(0.0), false, 1e-3);
  EXPECT_EQ(s.phase, ForcePhase::Approach);
  EXPECT_EQ(s.twist, (Twist() << 0, p.approach_speed, 0, 0, 0, 0).finished());
  s = loop.step(vision, pressing(1.5), false, 1e-3);
  EXPECT_EQ(s.phase, ForcePhase::Approach);
  s = loop.step(vision, pressing(2.1), false, 1e-3);  // reached: tracking from this step
  EXPECT_EQ(s.phase, ForcePhase::Track);
  EXPECT_DOUBLE_EQ(s.twist[1], 0.01 * (2.0 - 2.1));
  EXPECT_EQ(s.twist[0], vision[0]);
  EXPECT_EQ(s.twist.tail<3>(), vision.tail<3>());
  EXPECT_DOUBLE_EQ(s.force, 2.1);
  s = loop.step(vision, pressing(0.5), false, 1e-3);  // far below: bounded speed into the body
  EXPECT_DOUBLE_EQ(s.twist[1], p.max_speed);
  EXPECT_TRUE(loop.fault().empty());
}

TEST(ForceLoop, OverforceRetractsUntilReleasedThenRests) {
  ForceLoopParameters p;
  p.desired = 2.0;
  p.max = 5.0;
  ForceLoop loop(p);
  loop.step(Twist::Zero(), pressing(2.0), false, 1e-3);
  ForceStep s = loop.step(Twist::Constant(0.01), pressing(5.5), false, 1e-3);
  EXPECT_EQ(s.phase, ForcePhase::Retract);
  EXPECT_EQ(s.twist, (Twist() << 0, -p.retract_speed, 0, 0, 0, 0).finished());
  EXPECT_NE(loop.fault().find("above max"), std::string::npos) << loop.fault();
  s = loop.step(Twist::Constant(0.01), pressing(1.0), false, 1e-3);  // still touching: still retracting
  EXPECT_EQ(s.phase, ForcePhase::Retract);
  s = loop.step(Twist::Constant(0.01), pressing(0.0), false, 1e-3);
  EXPECT_EQ(s.phase, ForcePhase::Rest);
  EXPECT_EQ(s.twist, Twist::Zero());
  s = loop.step(Twist::Constant(0.01), pressing(3.0), false, 1e-3);  // rest is for good
  EXPECT_EQ(s.twist, Twist::Zero());
  EXPECT_NE(loop.fault().find("above max"), std::string::npos);
}

TEST(ForceLoop, SaturatedOrNonFiniteReadingsAndLostContactAreSafe) {
  ForceLoopParameters p;
  {
    ForceLoop loop(p);
    loop.step(Twist::Zero(), pressing(2.0), false, 1e-3);
    EXPECT_EQ(loop.step(Twist::Zero(), pressing(2.0), true, 1e-3).phase, ForcePhase::Retract);
    EXPECT_NE(loop.fault().find("saturated"), std::string::npos);
  }
  {
    ForceLoop loop(p);
    loop.step(Twist::Zero(), pressing(2.0), false, 1e-3);
    const ForceStep s = loop.step(Twist::Constant(0.01), pressing(std::nan("")), false, 1e-3);
    EXPECT_EQ(s.phase, ForcePhase::Rest);
    EXPECT_EQ(s.twist, Twist::Zero());
    EXPECT_NE(loop.fault().find("not finite"), std::string::npos);
  }
  {
    ForceLoop loop(p);
    loop.step(Twist::Zero(), pressing(2.0), false, 1e-3);
    const ForceStep s = loop.step(Twist::Constant(0.01), pressing(0.05), false, 1e-3);
    EXPECT_EQ(s.phase, ForcePhase::Rest);
    EXPECT_EQ(s.twist, Twist::Zero());
    EXPECT_NE(loop.fault().find("contact lost"), std::string::npos);
  }
  {
    p.approach_distance = 0.002;  // 2 mm at 5 mm/s: 400 steps of 1 ms
    ForceLoop loop(p);
    int steps = 0;
    while (loop.phase() == ForcePhase::Approach && steps < 1000) {
      loop.step(Twist::Zero(), pressing(0.0), false, 1e-3);
      ++steps;
    }
    EXPECT_EQ(loop.phase(), ForcePhase::Rest);
    EXPECT_NEAR(steps, 401, 1);
    EXPECT_NE(loop.fault().find("no contact"), std::string::npos);
  }
}

TEST(ForceLoop, PrioritySwitchingPausesVisionWithHysteresis) {
  ForceLoopParameters p;
  p.desired = 2.0;
  p.priority_above = 1.0;
  p.priority_below = 0.3;
  ForceLoop loop(p);
  const Twist vision = Twist::Constant(0.002);
  loop.step(vision, pressing(2.0), false, 1e-3);
  EXPECT_FALSE(loop.step(vision, pressing(2.8), false, 1e-3).vision_paused);  // 0.8 N: inside the band
  ForceStep s = loop.step(vision, pressing(3.2), false, 1e-3);                // 1.2 N: force first
  EXPECT_TRUE(s.vision_paused);
  EXPECT_EQ(s.twist[0], 0.0);
  EXPECT_LT(s.twist[1], 0.0);
  EXPECT_TRUE(loop.step(vision, pressing(2.5), false, 1e-3).vision_paused);  // 0.5 N: not yet back
  s = loop.step(vision, pressing(2.2), false, 1e-3);                         // 0.2 N: vision again
  EXPECT_FALSE(s.vision_paused);
  EXPECT_EQ(s.twist[0], vision[0]);
}

TEST(ForceLoop, BadParametersAreRefused) {
  ForceLoopParameters p;
  p.axis = 3;
  EXPECT_THROW(ForceLoop{p}, std::invalid_argument);
  p = {};
  p.max = 1.0;  // below desired
  EXPECT_THROW(ForceLoop{p}, std::invalid_argument);
  p = {};
  p.priority_above = 0.5;
  p.priority_below = 1.0;
  EXPECT_THROW(ForceLoop{p}, std::invalid_argument);
  p = {};
  p.gain = -0.01;
  EXPECT_THROW(ForceLoop{p}, std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo
