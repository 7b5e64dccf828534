// A shape that is not convex (a three-lobed "clover" body supplied through the Shape interface):
// the slicer finds its section on the grid and, since it is star-shaped, samples it by rays.
#include <gtest/gtest.h>

#include <numbers>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom {
namespace {

using testing::signedAreaOf;

/// F = |P| / g(φ) - 1 with g(φ) = R (1 + e cos 3φ), φ the azimuth about the shape's Z: a body whose
/// section by z = 0 is the polar curve r(φ) = g(φ) (star-shaped about the origin, not convex).
class Clover final : public Shape {
 public:
  Clover(double radius, double lobe) : Shape(Pose::identity()), radius_(radius), lobe_(lobe) {}
  double value(const Eigen::Vector3d& p) const override { return p.norm() / lobeRadius(p) - 1.0; }
  Eigen::Vector3d gradient(const Eigen::Vector3d& p) const override {
    const double phi = std::atan2(p.y(), p.x());
    const double g = lobeRadius(p), dg = -3.0 * radius_ * lobe_ * std::sin(3.0 * phi);
    const Eigen::Vector3d grad_phi = Eigen::Vector3d(-p.y(), p.x(), 0.0) / (p.x() * p.x() + p.y() * p.y());
    return p / (p.norm() * g) - p.norm() * dg / (g * g) * grad_phi;
  }
  double boundingRadius() const override { return radius_ * (1.0 + lobe_); }
  std::string kind() const override { return "clover"; }

 private:
  double lobeRadius(const Eigen::Vector3d& p) const {
    return radius_ * (1.0 + lobe_ * std::cos(3.0 * std::atan2(p.y(), p.x())));
  }
  double radius_, lobe_;
};

TEST(SlicerNonConvex, StarShapedCloverIsSampledOnItsSurface) {
  const double radius = 0.01, lobe = 0.25;
  Phantom phantom;
  phantom.add(std::make_unique<Clover>(radius, lobe));
  const auto contours = slice(phantom, Pose::identity(), {.points = 400});
  ASSERT_EQ(contours.size(), 1u);
  const Contour& contour = contours[0];
  ASSERT_EQ(contour.size(), 400u);
  double perimeter = 0.0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    perimeter += (contour.points[(i + 1) % contour.size()] - contour.points[i]).norm();
  }
  const double spacing = perimeter / 400.0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const Eigen::Vector3d p(contour.points[i].x(), contour.points[i].y(), 0.0);
    EXPECT_LT(std::abs(phantom.value(p)), 1e-12) << "vertex " << i;
    EXPECT_LT((contour.normals[i] - phantom.gradient(p).normalized()).norm(), 1e-12);
    // Polar samples (not the grid fallback): in increasing angle about the centroid, which the
    // three-fold symmetry puts at the origin (to within the L = 400 vs 3 mismatch), P_0 on +X.
    const Eigen::Vector2d& q = contour.points[(i + 1) % contour.size()];
    EXPECT_GT(std::remainder(std::atan2(q.y(), q.x()) - std::atan2(p.y(), p.x()), 2.0 * std::numbers::pi), 0.0) << i;
    // At uniform arc length: every edge one spacing (the polygon's perimeter / 400).
    EXPECT_NEAR((q - contour.points[i]).norm() / spacing, 1.0, 1e-2) << "edge " << i;
  }
  EXPECT_LT(std::abs(std::atan2(contour.points[0].y(), contour.points[0].x())), 1e-4);
  // ½ ∫ r(φ)^2 dφ = π R^2 (1 + e^2 / 2); the polygon is inscribed, so slightly less.
  const double exact_area = std::numbers::pi * radius * radius * (1.0 + lobe * lobe / 2.0);
  const double area = signedAreaOf(contour.points);
  EXPECT_GT(area, 0.0);
  EXPECT_NEAR(area / exact_area, 1.0, 1e-3);
  EXPECT_LT(area, exact_area);
}

}  // namespace
}  // namespace sonoservo::phantom
