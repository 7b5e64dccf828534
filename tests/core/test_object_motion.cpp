// The object's motion (core/object_motion.hpp): periodic and waypoint displacements, the
// rotation about the centre, the probe's view of the object, and the validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sonoservo/core/object_motion.hpp"

namespace sonoservo {
namespace {

Vector6d motionVector(double x, double y, double z, double a, double b, double c) {
  return (Vector6d() << x, y, z, a, b, c).finished();
}

TEST(ObjectMotion, NoneIsTheIdentity) {
  const ObjectMotion none;
  EXPECT_FALSE(none.moving());
  EXPECT_EQ(none.displacement(3.7).toVector(), Vector6d::Zero());
  const Pose probe = Pose::fromVector(motionVector(0.01, 0.02, 0.03, 0.1, 0.2, 0.3));
  EXPECT_EQ(none.objectView(probe, 1.0).toVector(), probe.toVector());
}

TEST(ObjectMotion, PeriodicIsASineOfTheGivenPeriodAndPhase) {
  const Vector6d amplitude = motionVector(0.01, 0, 0.004, 0, 0.05, 0);
  const ObjectMotion m = ObjectMotion::periodic(amplitude, 4.0, 0.3);
  for (double t : {0.0, 0.7, 1.0, 2.5, 4.0, 9.1}) {
    const Vector6d expected = amplitude * std::sin(2 * std::numbers::pi * t / 4.0 + 0.3);
    EXPECT_LT((m.displacementVector(t) - expected).norm(), 1e-15) << t;
  }
  EXPECT_LT((m.displacementVector(1.3) - m.displacementVector(5.3)).norm(), 1e-15);  // periodic
}

TEST(ObjectMotion, RotationTurnsAboutTheCentre) {
  const Eigen::Vector3d centre(0.0, 0.05, 0.01);
  const ObjectMotion m =
      ObjectMotion::periodic(motionVector(0, 0, 0, 0.2, -0.1, 0.3), 2.0, std::numbers::pi / 2, centre);
  const Pose d = m.displacement(0.0);  // sin(pi / 2) = 1: the full amplitude
  EXPECT_LT((d.transform(centre) - centre).norm(), 1e-15);
  EXPECT_LT((rotationToVector(d.rotation) - Eigen::Vector3d(0.2, -0.1, 0.3)).norm(), 1e-12);
}

TEST(ObjectMotion, TheProbeSeesTheObjectAtRestFromTheInverseDisplacement) {
  // A probe that moves with the object sees it as at rest: objectView(D probe) = probe.
  const ObjectMotion m =
      ObjectMotion::periodic(motionVector(0.01, -0.002, 0.004, 0.05, 0.0, -0.1), 3.0, 0.0, Eigen::Vector3d(0, 0.03, 0));
  const Pose probe = Pose::fromVector(motionVector(0.002, -0.01, 0.001, 0.1, -0.2, 0.05));
  const double t = 0.9;
  const Pose carried = m.displacement(t) * probe;
  EXPECT_LT(positionDistance(m.objectView(carried, t), probe), 1e-15);
  EXPECT_LT(rotationDistance(m.objectView(carried, t), probe), 1e-12);
}

TEST(ObjectMotion, WaypointsPassThroughEveryPoseSmoothly) {
  const std::vector<double> times = {1.0, 3.0, 4.0, 7.0};
  const std::vector<Vector6d> poses = {Vector6d::Zero(), motionVector(0.01, 0, 0, 0, 0, 0.1),
                                       motionVector(0.01, 0.005, 0, 0, 0, 0),
                                       motionVector(-0.002, 0, 0.003, 0.02, 0, 0)};
  const ObjectMotion m = ObjectMotion::waypoints(times, poses);
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_LT((m.displacementVector(times[i]) - poses[i]).norm(), 1e-15);
  EXPECT_EQ(m.displacementVector(-5.0), poses.front());  // held before the first time
  EXPECT_EQ(m.displacementVector(50.0), poses.back());   // and after the last
  // C1: the slope is continuous across the inner waypoints; the hand starts and stops at rest.
  const double h = 1e-6;
  auto slope = [&](double t) {
    return Vector6d((m.displacementVector(t + h) - m.displacementVector(t - h)) / (2 * h));
  };
  for (double t : {3.0, 4.0}) {
    const Vector6d left = (m.displacementVector(t) - m.displacementVector(t - h)) / h;
    const Vector6d right = (m.displacementVector(t + h) - m.displacementVector(t)) / h;
    EXPECT_LT((left - right).norm(), 1e-4) << t;
  }
  EXPECT_LT(slope(1.0 + 2 * h).norm(), 1e-4);
  EXPECT_LT(slope(7.0 - 2 * h).norm(), 1e-4);
}

TEST(ObjectMotion, BadParametersAreNamed) {
  auto message = [](auto make) {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([] { ObjectMotion::periodic(Vector6d::Zero(), 0.0, 0.0); }).find("motion.period"),
            std::string::npos);
  EXPECT_NE(
      message([] { ObjectMotion::periodic(Vector6d::Constant(std::nan("")), 1.0, 0.0); }).find("motion.amplitude"),
      std::string::npos);
  EXPECT_NE(message([] { ObjectMotion::waypoints({}, {}); }).find("motion.times"), std::string::npos);
  EXPECT_NE(message([] {
              ObjectMotion::waypoints({1.0, 1.0}, {Vector6d::Zero(), Vector6d::Zero()});
            }).find("increase strictly"),
            std::string::npos);
  EXPECT_NE(message([] {
              ObjectMotion::waypoints({1.0, 2.0}, {Vector6d::Zero()});
            }).find("motion.poses"),
            std::string::npos);
}

TEST(Pose, LogInvertsExp) {
  for (const Twist& xi :
       {Twist(motionVector(0.01, -0.02, 0.003, 0.2, -0.1, 0.4)), Twist(motionVector(1e-3, 0, 2e-3, 1e-5, 0, -2e-6)),
        Twist(motionVector(0.1, 0.2, 0.3, 0, 0, 0)), Twist(motionVector(0, 0, 0, 2.5, 0.3, -0.2))}) {
    EXPECT_LT((logSE3(expSE3(xi)) - xi).norm(), 1e-12) << xi.transpose();
  }
}

}  // namespace
}  // namespace sonoservo
