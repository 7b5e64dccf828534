// Our exact polygon moments (METHOD 2.3) against ViSP 3.5's vpMomentObject DENSE_POLYGON.
#include <gtest/gtest.h>
#include <visp3/core/vpMomentObject.h>
#include <visp3/core/vpPoint.h>

#include <random>

#include "sonoservo/core/features.hpp"
#include "sonoservo/core/moments.hpp"

namespace sonoservo {
namespace {

std::vector<Eigen::Vector2d> randomStar(std::mt19937& rng, int n, double scale, Eigen::Vector2d centre) {
  std::uniform_real_distribution<double> radius(0.4, 1.0);
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    const double r = scale * radius(rng);
    pts.push_back(centre + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  return pts;
}

// ViSP wants a closed vertex list (first point repeated) and its own orientation; moments come
// back signed by that orientation, so compare magnitudes' signs consistently through m00.
double vispMoment(const std::vector<Eigen::Vector2d>& pts, int i, int j, double& m00) {
  std::vector<vpPoint> vp;
  for (const auto& p : pts) {
    vpPoint q;
    q.set_x(p.x());
    q.set_y(p.y());
    vp.push_back(q);
  }
  vp.push_back(vp.front());
  vpMomentObject obj(3);
  obj.setType(vpMomentObject::DENSE_POLYGON);
  obj.fromVector(vp);
  m00 = obj.get(0, 0);
  return obj.get(i, j);
}

TEST(VispOracle, PolygonMomentsAgreeToRoundOff) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 600);
    const double scale = 0.005 + 0.03 * (rng() % 100) / 100.0;
    const auto pts =
        randomStar(rng, n, scale, {0.02 * ((rng() % 200) / 100.0 - 1), 0.03 * ((rng() % 200) / 100.0 - 1)});
    const RawMoments ours = polygonMoments(pts);
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; i + j <= 3; ++j) {
        double visp_m00 = 0;
        const double theirs = vispMoment(pts, i, j, visp_m00);
        const double sign = visp_m00 < 0 ? -1.0 : 1.0;  // orientation convention differs
        const double extent = scale + 0.05;
        EXPECT_NEAR(ours(i, j), sign * theirs, 1e-10 * std::abs(ours(0, 0)) * std::pow(extent, i + j))
            << "trial " << trial << " m" << i << j;
      }
  }
}

}  // namespace
}  // namespace sonoservo
