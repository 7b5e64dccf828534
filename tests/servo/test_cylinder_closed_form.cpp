// Closed forms for a cylinder section (thesis 3.59-3.70, METHOD 8.2): translating along the probe
// Z axis leaves the area unchanged (a_vz = 0), and the area and centroid rows are known exactly.
#include <gtest/gtest.h>

#include <numbers>

#include "sonoservo/core/features.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo {
namespace {

TEST(CylinderClosedForm, AreaCentroidAndRows) {
  const double R = 0.011;
  phantom::Phantom ph;
  const Pose shape = Pose::fromVector(Vector6d((Vector6d() << 0.003, -0.002, 0.001, 0.5, -0.4, 0.2).finished()));
  ph.add(phantom::makeCylinder(R, 0.2, shape));  // long: the plane never reaches a cap
  const Pose probe = Pose::fromVector(Vector6d((Vector6d() << 0.001, 0.002, -0.001, -0.2, 0.3, 0.1).finished()));
  const auto section = phantom::slice(ph, probe, {2000, std::nullopt}).at(0);
  const SectionFeatures f = computeSectionFeatures(section);

  Eigen::Vector3d u = probe.rotation.transpose() * shape.rotation * Eigen::Vector3d::UnitZ();  // axis in {Rs}
  if (u.z() < 0) u = -u;
  const double a = std::numbers::pi * R * R / u.z();
  EXPECT_NEAR(f.moments.area(), a, 2e-5 * a);  // 2000-point inscribed polygon deficit ~ 5e-6

  const double xg = f[Feature::Xg], yg = f[Feature::Yg], kx = u.x() / u.z(), ky = u.y() / u.z();
  RowVector6d La, Lxg, Lyg;
  La << 0, 0, 0, u.y(), -u.x(), 0;
  La *= std::numbers::pi * R * R / (u.z() * u.z());
  Lxg << -1, 0, kx, kx * yg, -kx * xg, yg;
  Lyg << 0, -1, ky, ky * yg, -ky * xg, -xg;
  const RowVector6d La_measured = f.row(Feature::SqrtA) * 2 * std::sqrt(f.moments.area());
  EXPECT_NEAR(La_measured[2], 0.0, 1e-5 * La.norm());  // a_vz = 0 (3.70)
  EXPECT_LT((La_measured - La).norm(), 2e-5 * La.norm());
  EXPECT_LT((f.row(Feature::Xg) - Lxg).norm(), 1e-5 * Lxg.norm());
  EXPECT_LT((f.row(Feature::Yg) - Lyg).norm(), 1e-5 * Lyg.norm());
}

}  // namespace
}  // namespace sonoservo
