// Random unions of 1-4 random primitives cut by random planes: whatever path the slicer takes,
// every contour it returns must be valid, counter-clockwise, on the surface and largest first.
#include <gtest/gtest.h>

#include <random>

#include "phantom_test_support.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::phantom {
namespace {

std::unique_ptr<Shape> randomShape(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.0, 1.0);
  Vector6d v;
  v << 0.02 * unit(rng), 0.02 * unit(rng), 0.02 * unit(rng), 2 * unit(rng), 2 * unit(rng), 2 * unit(rng);
  const Pose pose = Pose::fromVector(v);
  switch (rng() % 3) {
    case 0: return makeSphere(0.005 + 0.01 * size(rng), pose);
    case 1: return makeEllipsoid({0.004 + 0.01 * size(rng), 0.004 + 0.02 * size(rng), 0.004 + 0.03 * size(rng)}, pose);
    default: return makeCylinder(0.003 + 0.01 * size(rng), 0.005 + 0.02 * size(rng), pose);
  }
}

TEST(SlicerRandomUnions, EveryReturnedContourIsValid) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int sliced = 0, missed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Phantom phantom;
    for (int k = 0; k <= trial % 4; ++k) phantom.add(randomShape(rng));
    Vector6d v;
    v << 0.01 * unit(rng), 0.01 * unit(rng), 0.01 * unit(rng), 3 * unit(rng), 3 * unit(rng), 3 * unit(rng);
    const Pose probe = Pose::fromVector(v);
    std::vector<Contour> contours;
    try {
      contours = slice(phantom, probe, {.points = 120});
    } catch (const NoSection&) {
      ++missed;
      continue;
    } catch (const UnsupportedSection&) {
      continue;  // a genuine hole: allowed, and rare
    }
    ++sliced;
    double previous_area = std::numeric_limits<double>::infinity();
    for (const Contour& contour : contours) {
      ASSERT_EQ(contour.size(), 120u) << "trial " << trial;
      ASSERT_NO_THROW(validateContour(contour)) << "trial " << trial;
      const double area = testing::signedAreaOf(contour.points);
      EXPECT_GT(area, 0.0) << "trial " << trial;
      EXPECT_LE(area, previous_area) << "trial " << trial;
      previous_area = area;
      for (std::size_t i = 0; i < contour.size(); ++i) {
        const Eigen::Vector3d world = testing::worldPoint(probe, contour.points[i]);
        ASSERT_LT(std::abs(phantom.value(world)), 1e-11) << "trial " << trial << " vertex " << i;
        // An ordinary vertex carries its owner's normal; a corner copy the normal of one of the
        // surfaces that meet there (which side is checked on known geometry in test_slicer_corners).
        if (!testing::isCornerCopy(contour.points, i)) {
          ASSERT_LT((contour.normals[i] - (probe.rotation.transpose() * phantom.gradient(world)).normalized()).norm(),
                    1e-12)
              << "trial " << trial << " vertex " << i;
        } else {
          ASSERT_TRUE(testing::isNormalOfASurfaceThrough(phantom, probe, world, contour.normals[i]))
              << "trial " << trial << " vertex " << i;
        }
      }
    }
  }
  EXPECT_GT(sliced, 200);
  EXPECT_GT(missed, 10);
}

}  // namespace
}  // namespace sonoservo::phantom
