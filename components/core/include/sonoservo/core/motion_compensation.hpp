#pragma once
// Compensation of the object's motion (issue #13; docs/method.md §6.3). With a moving object the
// error moves by itself: de/dt = L v + de/dt|object, and the plain law v = -lambda L+ e (5.1)
// lags the motion. The object's part is measured each frame from the error's change, the
// interaction matrix and the probe's twist over the last period,
//   d_k = (e_k - e_{k-1}) / T - L_{k-1} v_{k-1},
// filtered, predicted one period ahead (the command acts until the next frame), and fed forward:
//   v = -lambda L+ e - L+ d^  =  -lambda L+ (e + d^ / lambda).
// Two estimators of d^, both per feature:
//  * kalman: a constant-velocity model (state d, dd/dt; white acceleration of density
//    process_sigma^2, measurement noise measurement_sigma), for any smooth motion;
//  * periodic: d(t) as a Fourier series of known period (constant + `harmonics` harmonics) fitted
//    by recursive least squares with forgetting, for breathing-like motion: it predicts the next
//    period from the last ones instead of extrapolating the last frames.
// Pure math: no clock, no DDS. Units: every feature's own (m, rad, -) per second.
#include <Eigen/Core>
#include <memory>
#include <string>

namespace sonoservo {
inline namespace core {

struct MotionCompensationParameters {
  enum class Type { None, Kalman, Periodic };
  Type type = Type::None;
  /// kalman: feature units per s^2 (white acceleration) and per s (rate measurement noise). The
  /// features mix units, but only the ratio sets the steady gain: one pair serves them all.
  double process_sigma = 1.0;
  double measurement_sigma = 0.05;
  /// periodic: the motion's period (s), harmonics, forgetting factor per frame (0 < f <= 1).
  double period = 4.0;
  int harmonics = 2;
  double forgetting = 0.995;
  /// Throws std::invalid_argument naming the parameter.
  void validate() const;
};

MotionCompensationParameters::Type parseCompensationType(const std::string& name);  ///< throws
std::string compensationTypeName(MotionCompensationParameters::Type type);

class FeatureMotionEstimator {
 public:
  virtual ~FeatureMotionEstimator() = default;
  /// The object's feature rate measured over the period ending at `time` (s): d_k above.
  /// Non-finite or wrongly sized input is ignored (returns false).
  virtual bool update(double time, const Eigen::VectorXd& measured_rate) = 0;
  /// d^ at `time` (s); zero before the first update.
  virtual Eigen::VectorXd predict(double time) const = 0;
  virtual void reset() = 0;
  virtual int size() const = 0;
};

/// The estimator of `parameters` for `features` features; nullptr for Type::None.
std::unique_ptr<FeatureMotionEstimator> makeFeatureMotionEstimator(const MotionCompensationParameters& parameters,
                                                                   int features);

}  // namespace core
}  // namespace sonoservo
