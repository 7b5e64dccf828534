#include "sonoservo/estimation/normal_outliers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sonoservo::estimation {
namespace {

// Component-wise median of the defined normals among `count` cyclic neighbours starting at
// `first` going in direction `step`, normalised; zero when none is defined.
Eigen::Vector3d sideMedian(const Eigen::Matrix3Xd& normals, Eigen::Index centre, int step, int count) {
  const Eigen::Index size = normals.cols();
  std::array<std::vector<double>, 3> components;
  for (int k = 1; k <= count; ++k) {
    const Eigen::Index j = ((centre + step * k) % size + size) % size;
    if (normals.col(j).squaredNorm() == 0.0) continue;
    for (int c = 0; c < 3; ++c) components[c].push_back(normals(c, j));
  }
  if (components[0].empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d median;
  for (int c = 0; c < 3; ++c) {
    auto& v = components[c];
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    median[c] = v[v.size() / 2];
  }
  const double length = median.norm();
  return length > 0.0 ? Eigen::Vector3d(median / length) : Eigen::Vector3d::Zero();
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

}  // namespace

void NormalOutlierOptions::validate() const {
  if (!(max_angle >= 0.0) || !std::isfinite(max_angle) || max_angle > M_PI)
    throw std::invalid_argument("normal outlier option 'max_angle' must lie in [0, pi] rad");
  if (window < 1) throw std::invalid_argument("normal outlier option 'window' must be >= 1");
}

int replaceNormalOutliers(Eigen::Matrix3Xd& normals, const NormalOutlierOptions& options) {
  if (options.max_angle <= 0.0 || normals.cols() < 2 * options.window + 1) return 0;
  const Eigen::Matrix3Xd original = normals;  // decisions use the unfiltered normals only
  int replaced = 0;
  for (Eigen::Index i = 0; i < original.cols(); ++i) {
    const Eigen::Vector3d n = original.col(i);
    if (n.squaredNorm() == 0.0) continue;
    const Eigen::Vector3d left = sideMedian(original, i, -1, options.window);
    const Eigen::Vector3d right = sideMedian(original, i, +1, options.window);
    const double to_left = left.squaredNorm() > 0.0 ? angleBetween(n, left) : M_PI;
    const double to_right = right.squaredNorm() > 0.0 ? angleBetween(n, right) : M_PI;
    if (std::min(to_left, to_right) <= options.max_angle) continue;
    const Eigen::Vector3d& closer = to_left <= to_right ? left : right;
    if (closer.squaredNorm() == 0.0) continue;
    normals.col(i) = closer;
    ++replaced;
  }
  return replaced;
}

}  // namespace sonoservo::estimation
