#pragma once
// Minimisation of convex functions by golden-section search. Convex F restricted to a line or a
// plane stays convex (hence unimodal), which is all golden sections need; no smoothness is
// assumed, so the capped cylinder's kinked F is fine.
#include <Eigen/Core>
#include <cmath>

#include "plane_restriction.hpp"

namespace sonoservo::phantom::detail {

struct LineMinimum {
  double argument;
  double value;
};

/// Minimum of a unimodal f on [low, high]; the bracket shrinks by 0.618 per iteration.
template <class Function>
LineMinimum minimiseOnSegment(const Function& f, double low, double high, int iterations = 60) {
  constexpr double kInverseGolden = 0.6180339887498949;
  double a = low, b = high;
  double x1 = b - kInverseGolden * (b - a), x2 = a + kInverseGolden * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 <= f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - kInverseGolden * (b - a);
      f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + kInverseGolden * (b - a);
      f2 = f(x2);
    }
  }
  return f1 <= f2 ? LineMinimum{x1, f1} : LineMinimum{x2, f2};
}

struct PlaneMinimum {
  Eigen::Vector2d point;
  double value;
};

/// Minimum of a convex f(p) over a box: the partial minimum g(x) = min_y f(x, y) is convex too, so
/// nested golden sections work.
template <class Function>
PlaneMinimum minimiseOnBox(const Function& f, const Box2& box, int iterations = 36) {
  auto row_minimum = [&](double x) {
    return minimiseOnSegment([&](double y) { return f(Eigen::Vector2d(x, y)); }, box.low.y(), box.high.y(), iterations);
  };
  const LineMinimum best_x =
      minimiseOnSegment([&](double x) { return row_minimum(x).value; }, box.low.x(), box.high.x(), iterations);
  const LineMinimum best_y = row_minimum(best_x.argument);
  return {Eigen::Vector2d(best_x.argument, best_y.argument), best_y.value};
}

}  // namespace sonoservo::phantom::detail
