// Safety of the pipeline (issue #3): NaN input, lost section, contour jump, no excitation, bad
// parameters; the |K| guard of METHOD 12.1.
#include <gtest/gtest.h>

#include "ellipsoid_section.hpp"
#include "sonoservo/estimation/model_free_normals.hpp"

namespace sonoservo::estimation {
namespace {

using testing::Ellipsoid;

double medianErrorDeg(const ModelFreeResult& result, const Ellipsoid& ellipsoid, const Pose& pose) {
  std::vector<double> errors;
  for (std::size_t i = 0; i < result.points.size(); ++i)
    errors.push_back(testing::angleBetween(result.normals[i], ellipsoid.normalAt(pose, result.points[i])) * 180 / M_PI);
  return testing::quantile(errors, 0.5);
}

// Runs the curved-line pipeline through its start-up on the ellipsoid and returns the pose reached.
Pose warmUp(ModelFreeNormals& pipeline, const Ellipsoid& ellipsoid, int frames) {
  Pose pose = testing::ellipsoidStartPose();
  for (int k = 0; k < frames; ++k) {
    const ModelFreeResult r = pipeline.update(ellipsoid.section(pose, 517), pose);
    EXPECT_EQ(r.status.health, k < pipeline.config().estimator.n_ls - 1 ? Health::WarmingUp : Health::Ok)
        << "frame " << k << ": " << r.status.reason;
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), 0.04);
  }
  return pose;
}

TEST(Health, WarmsUpThenOk) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline;
  warmUp(pipeline, ellipsoid, 25);
  EXPECT_TRUE(pipeline.initialFrame().frozen());
  EXPECT_LT((pipeline.initialFrame().worldTInitial().translation - testing::ellipsoidStartPose().translation).norm(),
            1e-15);
}

TEST(Health, NanContourIsAFaultAndLeavesStateUntouched) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline;
  const Pose pose = warmUp(pipeline, ellipsoid, 25);
  const Eigen::VectorXd before = pipeline.estimator().parameterVector(7);
  Contour bad = ellipsoid.section(pose, 517);
  bad.points[40].y() = std::nan("");
  const ModelFreeResult r = pipeline.update(bad, pose);
  EXPECT_EQ(r.status.health, Health::Fault);
  EXPECT_FALSE(r.status.usable());
  EXPECT_NE(r.status.reason.find("not finite"), std::string::npos) << r.status.reason;
  EXPECT_TRUE(r.normals.empty());
  EXPECT_EQ(pipeline.estimator().parameterVector(7), before);
  EXPECT_EQ(pipeline.estimator().framesUsed(), 25);
  EXPECT_TRUE(pipeline.estimator().stateFinite());
  // The next good frame is fine again.
  const ModelFreeResult next = pipeline.update(ellipsoid.section(pose, 517), pose);
  EXPECT_TRUE(next.status.usable()) << next.status.reason;
  EXPECT_LT(medianErrorDeg(next, ellipsoid, pose), 0.1);
}

TEST(Health, LostSectionAndBadPoseAreFaults) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline;
  const Pose pose = warmUp(pipeline, ellipsoid, 22);
  const ModelFreeResult lost = pipeline.update(Contour{}, pose);
  EXPECT_EQ(lost.status.health, Health::Fault);
  EXPECT_NE(lost.status.reason.find("section lost"), std::string::npos) << lost.status.reason;
  Pose nan_pose = pose;
  nan_pose.rotation(0, 1) = std::nan("");
  const ModelFreeResult bad_pose = pipeline.update(ellipsoid.section(pose, 517), nan_pose);
  EXPECT_EQ(bad_pose.status.health, Health::Fault);
  EXPECT_NE(bad_pose.status.reason.find("pose"), std::string::npos);
  EXPECT_TRUE(pipeline.estimator().stateFinite());
}

TEST(Health, ContourJumpIsAFaultThenAccepted) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline;
  const Pose pose = warmUp(pipeline, ellipsoid, 25);
  Contour jumped = ellipsoid.section(pose, 517);
  for (Eigen::Vector2d& p : jumped.points) p.x() += 0.01;  // 1 cm in one frame: tracking error
  const ModelFreeResult r = pipeline.update(jumped, pose);
  EXPECT_EQ(r.status.health, Health::Fault);
  EXPECT_NE(r.status.reason.find("jumped"), std::string::npos) << r.status.reason;
  EXPECT_EQ(pipeline.estimator().framesUsed(), 25);
  // A lasting displacement is accepted from the next frame on (no permanent lock-out).
  EXPECT_NE(pipeline.update(jumped, pose).status.health, Health::Fault);
}

TEST(Health, SurvivesStillPeriodWithBoundedCovariance) {
  // Two-target scenario (SCENARIOS 3): reach, stay still 500 frames, move again.
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline;
  Pose pose = warmUp(pipeline, ellipsoid, 40);
  const double bound = 1.0 / pipeline.config().estimator.effectiveBeta0();
  ModelFreeResult r;
  for (int k = 0; k < 500; ++k) {
    r = pipeline.update(ellipsoid.section(pose, 517), pose);
    ASSERT_LE(pipeline.estimator().maxCovariance(), bound * (1 + 1e-6));
    ASSERT_TRUE(pipeline.estimator().stateFinite());
  }
  EXPECT_EQ(r.status.health, Health::Degraded);
  EXPECT_NE(r.status.reason.find("no excitation"), std::string::npos) << r.status.reason;
  EXPECT_LT(medianErrorDeg(r, ellipsoid, pose), 0.1);  // the estimate did not drift while still
  for (int k = 0; k < 20; ++k) {
    pose = applyBodyTwist(pose, testing::ellipsoidCrossingTwist(), 0.04);
    r = pipeline.update(ellipsoid.section(pose, 517), pose);
  }
  EXPECT_EQ(r.status.health, Health::Ok) << r.status.reason;
  EXPECT_LT(medianErrorDeg(r, ellipsoid, pose), 0.1);
}

TEST(Health, ReturnsResampledInputNormalsForComparison) {
  const Ellipsoid ellipsoid;
  ModelFreeNormals pipeline;
  const Pose pose = testing::ellipsoidStartPose();
  const ModelFreeResult r = pipeline.update(ellipsoid.section(pose, 517), pose);
  ASSERT_EQ(r.points.size(), 400u);
  ASSERT_EQ(r.normals.size(), 400u);
  ASSERT_EQ(r.input_normals.size(), 400u);
  EXPECT_EQ(r.status.health, Health::WarmingUp);
}

TEST(Parameters, ValidationNamesTheParameter) {
  auto expectRejected = [](EstimatorParameters p, const std::string& name, int dimension = 6) {
    try {
      p.validate(dimension);
      ADD_FAILURE() << "accepted bad " << name;
    } catch (const InvalidParameter& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  };
  const EstimatorParameters good = EstimatorParameters::defaultsFor(Method::CurvedLine);
  EXPECT_NO_THROW(good.validate(6));
  EstimatorParameters p = good;
  p.beta = 0.0;
  expectRejected(p, "beta");
  p = good;
  p.beta = 1.5;
  expectRejected(p, "beta");
  p = good;
  p.f0 = -1;
  expectRejected(p, "f0");
  p = good;
  p.beta0 = 1.0;  // f0 = 5e3 > 1/beta0
  expectRejected(p, "f0");
  p = good;
  p.beta0 = std::nan("");
  expectRejected(p, "beta0");
  p = good;
  p.epsilon0 = -1e-3;
  expectRejected(p, "epsilon0");
  p = good;
  p.n_ls = 5;
  expectRejected(p, "n_ls", 6);
  p = good;
  p.segment_points = 20;
  expectRejected(p, "segment_points");
  p = good;
  p.segment_points = 5;
  expectRejected(p, "segment_points");
  p = good;
  p.length_scale = 0.0;
  expectRejected(p, "length_scale");
  EXPECT_DOUBLE_EQ(good.effectiveBeta0(), 1.0 / (20.0 * good.f0));  // thesis rule when unset
  for (Method m : {Method::StraightLine, Method::CurvedLine, Method::Quadric, Method::Kalman}) {
    EXPECT_NO_THROW(EstimatorParameters::defaultsFor(m).validate(parameterDimension(m)));
    EXPECT_EQ(parseMethod(methodName(m)), m);
  }
  EXPECT_THROW(parseMethod("spline"), InvalidParameter);
  EXPECT_THROW(parseStartUp("warm"), InvalidParameter);
  ModelFreeConfig config;
  config.estimator.n_ls = 2;
  EXPECT_THROW(ModelFreeNormals{config}, InvalidParameter);
}

TEST(KGuard, ClipsToKMaxAndFallsBackToPreviousNormal) {
  // Kx, Ky of (3.28) for a normal (fx, fy, fz).
  const Eigen::Vector3d n(0.3, -0.4, 0.5);
  const double kx = n.x() * n.z() / (n.x() * n.x() + n.y() * n.y()),
               ky = n.y() * n.z() / (n.x() * n.x() + n.y() * n.y());
  EXPECT_NEAR(kMagnitude(n), std::hypot(kx, ky), 1e-15);

  Eigen::Matrix2Xd tangents(2, 3);
  tangents << 1, 0, 1, 0, 1, 0;
  Eigen::Matrix3Xd normals(3, 3);
  normals.col(0) = Eigen::Vector3d(1e-4, 0.0, 1.0).normalized();  // |K| = 1e4
  normals.col(1) = Eigen::Vector3d(0.6, 0.0, 0.8);                // |K| = 1.33: untouched
  normals.col(2).setZero();                                       // undefined
  NormalGuard clip({KGuardMode::Clip, 20.0});
  Eigen::Matrix3Xd clipped = normals;
  EXPECT_EQ(clip.apply(clipped, tangents), 2);
  EXPECT_NEAR(kMagnitude(clipped.col(0)), 20.0, 1e-9);
  EXPECT_GT(clipped.col(0).x(), 0.0);  // in-plane direction kept
  EXPECT_EQ(clipped.col(1), normals.col(1));
  EXPECT_NEAR(clipped.col(2).norm(), 1.0, 1e-12);  // replaced by the in-plane outward normal
  EXPECT_NEAR(clipped.col(2).dot(Eigen::Vector3d(0, -1, 0)), 1.0, 1e-12);

  NormalGuard previous({KGuardMode::PreviousNormal, 20.0});
  Eigen::Matrix3Xd first = normals;
  first.col(0) = Eigen::Vector3d(0.8, 0.0, 0.6);
  first.col(2) = Eigen::Vector3d(0.0, -1.0, 0.0);
  previous.apply(first, tangents);
  Eigen::Matrix3Xd second = normals;
  EXPECT_EQ(previous.apply(second, tangents), 2);
  EXPECT_EQ(second.col(0), first.col(0));
  EXPECT_EQ(second.col(2), first.col(2));
  EXPECT_THROW(NormalGuard({KGuardMode::Clip, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::estimation
