#pragma once
// Tuning of the model-free normal estimators (METHOD 9.4-9.9, erratum 11.2/11.3) and of the
// Kalman variant. Lengths are SI; the estimator gains are defined on a regressor made
// dimensionless by `length_scale` (see UNITS.md for the conversion rule from the thesis's cm).
#include <optional>
#include <stdexcept>
#include <string>

namespace sonoservo::estimation {

/// Raised for a bad parameter value; the message names the parameter.
class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Which local model of the surface is fitted per contour index (METHOD 9.4-9.6).
enum class Method {
  StraightLine,  ///< 3-D line through same-index points, n = 4 (METHOD 9.4)
  CurvedLine,    ///< 3-D parabola through same-index points, n = 6 (METHOD 9.5)
  Quadric,       ///< quadric patch on an N-point segment, n = 6 (METHOD 9.6)
  Kalman,        ///< random-walk Kalman filter on the curved-line model (thesis future work)
};

/// Scenario key value <-> Method: "straight_line", "curved_line", "quadric", "kalman".
Method parseMethod(const std::string& name);
std::string methodName(Method method);

/// How the estimates start (METHOD 9.8, 9.9).
enum class StartUp {
  SlsThenRecursive,  ///< sliding LS over the first n_ls frames, then RLS (or Kalman) seeded with it
  SlsOnly,           ///< sliding LS over the last n_ls frames for the whole run
  RecursiveOnly,     ///< RLS (or Kalman) from Theta = 0, F = f0 I (thesis E1-E3)
};
StartUp parseStartUp(const std::string& name);  ///< "sls_then_rls", "sls_only", "rls_only"
std::string startUpName(StartUp start_up);

struct EstimatorParameters {
  double beta = 0.9;            ///< forgetting factor, (0, 1]                       (4.9)
  std::optional<double> beta0;  ///< stabilisation; unset -> 1/(20 f0) (METHOD 9.7)   (4.9)
  double f0 = 5e3;              ///< initial covariance F = f0 I, 0 < f0 <= 1/beta0   (4.8)
  double epsilon0 = 1e-10;      ///< SLS threshold on normalised eigenvalues, >= 0     (4.30)
  int n_ls = 20;                ///< SLS window (frames), >= dim Theta
  int segment_points = 21;      ///< quadric segment length N, odd >= 7               (4.21)
  StartUp start_up = StartUp::SlsThenRecursive;
  /// Reference length (m) that makes the regressor dimensionless: every point coordinate is
  /// divided by it before Phi is formed. With 0.01 m the thesis's cm tunings apply unchanged.
  double length_scale = 0.01;
  /// Kalman only: std-dev of the contour point noise, m (measurement noise R = (sigma/scale)^2).
  double kalman_measurement_sigma = 4e-4;
  /// Kalman only: std-dev of the random walk of each dimensionless parameter per length_scale the
  /// index's point travels in {Ri} (Q = (q step)^2 I): the local model drifts with the distance
  /// slid along the surface, so a still probe adds no covariance. 0.5 reaches F1 in 600 frames.
  double kalman_process_sigma = 0.5;

  /// beta0 if set, else the thesis rule 1/(20 f0).
  double effectiveBeta0() const { return beta0 ? *beta0 : 1.0 / (20.0 * f0); }

  /// The thesis's tuning of each method (SCENARIOS 2b/2c: F1, C1, C10), which works on
  /// organ-sized objects in SI through length_scale = 0.01 m.
  static EstimatorParameters defaultsFor(Method method);

  /// Throws InvalidParameter naming the first bad parameter. `dimension` = dim Theta of the
  /// method (n_ls must be at least that); pass 0 to skip that check.
  void validate(int dimension = 0) const;
};

/// dim Theta of a method (4 or 6), as counted in the thesis.
int parameterDimension(Method method);

}  // namespace sonoservo::estimation
