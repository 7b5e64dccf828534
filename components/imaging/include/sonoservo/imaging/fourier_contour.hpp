#pragma once
// A star-shaped closed curve in polar form about a centre c (METHOD 10.1 [decision]):
//   r(θ) = a0 + Σ_{k=1..K} (a_k cos kθ + b_k sin kθ),   P(θ) = c + r(θ) (cos θ, sin θ)
// with the analytic tangent dP/dθ = r'(θ) (cos θ, sin θ) + r(θ) (-sin θ, cos θ) (METHOD 9.10).
#include <Eigen/Core>
#include <vector>

namespace sonoservo::imaging {

class FourierContour {
 public:
  FourierContour() = default;
  /// coefficients = (a0, a1, b1, ..., aK, bK); throws std::invalid_argument on an even size or NaN.
  FourierContour(const Eigen::Vector2d& centre, const Eigen::VectorXd& coefficients);
  static FourierContour circle(const Eigen::Vector2d& centre, double radius, int harmonics);

  int harmonics() const { return static_cast<int>((coefficients_.size() - 1) / 2); }
  const Eigen::Vector2d& centre() const { return centre_; }
  const Eigen::VectorXd& coefficients() const { return coefficients_; }

  double radius(double theta) const;
  double radiusDerivative(double theta) const;  ///< dr/dθ
  Eigen::Vector2d point(double theta) const;
  Eigen::Vector2d tangent(double theta) const;  ///< dP/dθ (not normalised), counter-clockwise
  /// Exact enclosed area ½∫r² dθ = π (a0² + ½ Σ (a_k² + b_k²)) (valid while r > 0).
  double area() const;
  /// Area centroid, by quadrature of (1/3A)∫ r³ (cos θ, sin θ) dθ.
  Eigen::Vector2d centroid(int samples = 256) const;
  double minimumRadius(int samples = 256) const;
  /// Points at θ_j = 2π j / count, j = 0..count-1 (P1 on the +X ray, counter-clockwise, METHOD 9.2).
  std::vector<Eigen::Vector2d> samplePoints(int count) const;
  std::vector<Eigen::Vector2d> sampleUnitTangents(int count) const;

  /// The same curve expressed about another centre (refit by least squares on dense samples).
  FourierContour recentred(const Eigen::Vector2d& new_centre, int samples = 256) const;

  /// Row of the design matrix: (1, cos θ, sin θ, ..., cos Kθ, sin Kθ).
  static Eigen::RowVectorXd basis(double theta, int harmonics);

 private:
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  Eigen::VectorXd coefficients_ = Eigen::VectorXd::Zero(1);
};

/// Weighted, regularised least-squares fit of r(θ) to samples (θ_i, r_i, w_i):
///   min Σ w_i (r_i - r(θ_i))² + smoothness Σ_k k⁴ (a_k² + b_k²) + prior_weight |x - prior|²
/// prior may be empty (no temporal term). Throws std::invalid_argument on mismatched sizes.
Eigen::VectorXd fitFourierRadius(const std::vector<double>& theta, const std::vector<double>& radius,
                                 const std::vector<double>& weight, int harmonics, double smoothness,
                                 const Eigen::VectorXd& prior, double prior_weight);

/// Fits a Fourier contour to a polygon that is star-shaped about its centroid (points in metres).
FourierContour fourierFromPolygon(const std::vector<Eigen::Vector2d>& points, int harmonics);

}  // namespace sonoservo::imaging
