#pragma once
// Per-index estimation kernels (METHOD 9.7, 9.8), written on the data moments of one frame:
//   A = Phi Phi^T  (n x n information of the frame),   B = Phi Y^T  (n x c).
// The line models share one regressor between their x- and y-equations, so their full (4.5)/(4.15)
// problem is block-diagonal with two identical blocks: it is solved exactly as one k x k
// information matrix (k = 2 or 3) with c = 2 right-hand sides. The quadric has c = 1.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace sonoservo::estimation {

/// Max-abs entry of Phi Phi^T, the SLS normalisation m_i of (4.26). Equal for the full and the
/// block-reduced line problems.
template <class Square>
double slsNormalisation(const Square& frame_information) {
  return frame_information.cwiseAbs().maxCoeff();
}

/// Stabilised RLS step (4.8, 4.9 / 4.16, erratum 11.2):
///   F^-1 <- beta F^-1 + A + (1 - beta) beta0 I ;  Theta <- Theta + F (B - A Theta).
/// `information` holds F^-1; the gain is applied by a Cholesky solve, never an inverse.
template <class Square, class Params>
void stabilisedRlsUpdate(Square& information, Params& theta, const Square& frame_information,
                         const Params& frame_moment, double beta, double beta0) {
  information = beta * information + frame_information;
  information.diagonal().array() += (1.0 - beta) * beta0;
  const Eigen::LLT<Square> cholesky(information);
  theta += cholesky.solve(frame_moment - frame_information * theta);
}

/// Sliding-LS solution (4.28-4.30, erratum 11.3, decision: threshold on rho_r = lambda_r/lambda_1):
/// well-excited eigen-directions of Gam take the LS value, the others keep `previous`.
template <class Square, class Params>
Params slsSolve(const Square& gamma, const Params& moment, const Params& previous, double epsilon0) {
  const Eigen::SelfAdjointEigenSolver<Square> eigen(gamma);
  const auto& lambda = eigen.eigenvalues();  // ascending
  const auto& q = eigen.eigenvectors();
  const double lambda_max = lambda(lambda.size() - 1);
  if (!(lambda_max > 0.0)) return previous;  // Gam = 0: no information at all (l = 0)
  Params theta = Params::Zero(previous.rows(), previous.cols());
  for (Eigen::Index r = 0; r < lambda.size(); ++r) {
    const auto direction = q.col(r);
    if (lambda(r) / lambda_max > epsilon0)
      theta += direction * (direction.transpose() * moment) / lambda(r);
    else
      theta += direction * (direction.transpose() * previous);
  }
  return theta;
}

/// Random-walk Kalman step in information form (the thesis's future-work estimator):
///   predict  P <- P + q2 I ;  update  P^-1 <- P^-1 + A / r2 ;  Theta <- Theta + P (B - A Theta) / r2.
/// With one shared regressor per equation this is the textbook filter with R = r2 I.
/// The prediction is skipped once a diagonal entry of P would pass `max_variance`, so that a
/// still probe (no information) cannot inflate P without bound: lambda_max(P) <= n max_variance.
template <class Square, class Params>
void kalmanUpdate(Square& covariance, Params& theta, const Square& frame_information, const Params& frame_moment,
                  double process_variance, double measurement_variance, double max_variance) {
  Square predicted = covariance;
  if (predicted.diagonal().maxCoeff() + process_variance <= max_variance)
    predicted.diagonal().array() += process_variance;
  constexpr bool small_fixed = Square::RowsAtCompileTime != Eigen::Dynamic && Square::RowsAtCompileTime <= 4;
  if constexpr (small_fixed) {  // Eigen's closed-form inverse: both matrices are SPD and well scaled
    covariance = (predicted.inverse() + frame_information / measurement_variance).inverse();
  } else {
    const Square identity = Square::Identity(covariance.rows(), covariance.cols());
    const Square information = Eigen::LLT<Square>(predicted).solve(identity) + frame_information / measurement_variance;
    covariance = Eigen::LLT<Square>(information).solve(identity);
  }
  theta += covariance * (frame_moment - frame_information * theta) / measurement_variance;
}

}  // namespace sonoservo::estimation
