#pragma once
// One interface for the per-contour-index normal estimators (METHOD 9.4-9.8), batched over the
// L indices: each index i has its own Theta and F^-1, stored in contiguous arrays.
#include <Eigen/Core>
#include <memory>

#include "sonoservo/estimation/parameters.hpp"

namespace sonoservo::estimation {

/// What one frame gives the estimators, for the L resampled points.
struct EstimationFrame {
  Eigen::Matrix3Xd points_initial;  ///< 3 x L, same-index points in {Ri}, metres (METHOD 9.3)
  Eigen::Matrix2Xd image_tangents;  ///< 2 x L, unit in-image tangents s_di (probe frame, CCW)
  Eigen::Matrix3d probe_R_initial = Eigen::Matrix3d::Identity();  ///< sRi, maps {Ri} vectors to {Rs}

  /// Throws std::invalid_argument for a size other than L or non-finite entries.
  void validate(Eigen::Index point_count) const;
};

class NormalEstimator {
 public:
  virtual ~NormalEstimator() = default;

  virtual Method method() const = 0;
  virtual int pointCount() const = 0;
  virtual const EstimatorParameters& parameters() const = 0;

  /// Back to Theta = 0 and the start of the start-up sequence (METHOD 9.9).
  virtual void reset() = 0;
  /// Updates the L estimators with one frame and recomputes the normals. Throws
  /// std::invalid_argument for a bad frame, leaving the state untouched.
  virtual void update(const EstimationFrame& frame) = 0;
  /// Recomputes the normals for `frame` from the current Theta without updating it (a frame the
  /// update gate skips: the curve models' tangent depends on where the point lies). Throws
  /// std::invalid_argument for a bad frame.
  virtual void evaluate(const EstimationFrame& frame) = 0;

  /// 3 x L unit normals s∇F of the last frame in the probe frame, in-plane part pointing out of
  /// the section. A column is zero when undefined (tangent estimate parallel to s_di).
  virtual const Eigen::Matrix3Xd& normals() const = 0;
  /// 3 x L estimate in {Ri}: the unit 3-D tangent i_dt (line models) or the unit i∇F (quadric).
  virtual const Eigen::Matrix3Xd& initialFrameDirections() const = 0;
  /// Theta of one index in the thesis's order ((4.3), (4.12), (4.18)), for the dimensionless
  /// regressor (lengths divided by length_scale; see UNITS.md).
  virtual Eigen::VectorXd parameterVector(int index) const = 0;

  virtual long framesUsed() const = 0;     ///< frames since reset
  virtual bool warmingUp() const = 0;      ///< still inside the first n_ls frames
  virtual int repairedPoints() const = 0;  ///< indices whose last update was undone (non-finite)
  /// Largest eigenvalue of F (RLS) or P (Kalman) over all indices; 0 during SLS. Bounded by the
  /// stabilisation term (METHOD 9.7).
  virtual double maxCovariance() const = 0;
  virtual bool stateFinite() const = 0;
};

/// Builds the estimator of `method` for L = point_count indices; validates the parameters.
std::unique_ptr<NormalEstimator> makeNormalEstimator(Method method, const EstimatorParameters& parameters,
                                                     int point_count);

}  // namespace sonoservo::estimation
