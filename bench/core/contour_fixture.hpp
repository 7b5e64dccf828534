#pragma once
#include <cmath>
#include <vector>

#include "sonoservo/core/contour.hpp"

// A 400-point asymmetric section with analytic normals, like the slicer delivers.
inline sonoservo::Contour benchContour(int n) {
  sonoservo::Contour c;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    const double r = 0.012 * (1 + 0.25 * std::cos(t) + 0.1 * std::sin(2 * t) + 0.05 * std::cos(3 * t));
    c.points.emplace_back(0.004 + r * std::cos(t), 0.02 + r * std::sin(t));
    c.normals.emplace_back(std::cos(t), std::sin(t), 0.3 + 0.2 * std::sin(t));
  }
  return c;
}
