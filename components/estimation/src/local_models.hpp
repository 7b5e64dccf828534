#pragma once
// The three local surface models of chapter 4, as per-index regressors on the dimensionless
// points p = iP / length_scale in {Ri}. Each gives the frame moments A = Phi Phi^T, B = Phi Y^T
// of its block-reduced problem (see least_squares.hpp) and the direction whose normal is used.
#include <Eigen/Core>

namespace sonoservo::estimation::detail {

/// ix = eta1 iz + eta0, iy = tau1 iz + tau0 (4.3). Block rows (eta1|tau1), (eta0|tau0).
struct StraightLineModel {
  static constexpr int kDimension = 2;
  static constexpr int kOutputs = 2;
  static constexpr bool kSurfaceGradient = false;
  using Square = Eigen::Matrix<double, kDimension, kDimension>;
  using Params = Eigen::Matrix<double, kDimension, kOutputs>;

  void moments(const Eigen::Matrix3Xd& points, Eigen::Index i, Square& a, Params& b) const {
    const Eigen::Vector3d p = points.col(i);
    const Eigen::Vector2d phi(p.z(), 1.0);  // (4.5)
    a.noalias() = phi * phi.transpose();
    b.noalias() = phi * p.head<2>().transpose();
  }
  /// i_dt (4.10), unnormalised.
  Eigen::Vector3d direction(const Params& theta, const Eigen::Matrix3Xd&, Eigen::Index) const {
    return {theta(0, 0), theta(0, 1), 1.0};
  }
  Eigen::VectorXd thesisOrder(const Params& theta) const {  // (eta1, tau1, eta0, tau0)
    return (Eigen::VectorXd(4) << theta(0, 0), theta(0, 1), theta(1, 0), theta(1, 1)).finished();
  }
};

/// ix = eta2 iz^2 + eta1 iz + eta0, iy likewise with tau (4.12). Block rows (eta2|tau2), (eta1|tau1), (eta0|tau0).
struct CurvedLineModel {
  static constexpr int kDimension = 3;
  static constexpr int kOutputs = 2;
  static constexpr bool kSurfaceGradient = false;
  using Square = Eigen::Matrix<double, kDimension, kDimension>;
  using Params = Eigen::Matrix<double, kDimension, kOutputs>;

  void moments(const Eigen::Matrix3Xd& points, Eigen::Index i, Square& a, Params& b) const {
    const Eigen::Vector3d p = points.col(i);
    const Eigen::Vector3d phi(p.z() * p.z(), p.z(), 1.0);  // (4.15)
    a.noalias() = phi * phi.transpose();
    b.noalias() = phi * p.head<2>().transpose();
  }
  /// i_dt (4.14, 4.17) at the current point's iz, unnormalised.
  Eigen::Vector3d direction(const Params& theta, const Eigen::Matrix3Xd& points, Eigen::Index i) const {
    const double z = points(2, i);
    return {2.0 * theta(0, 0) * z + theta(1, 0), 2.0 * theta(0, 1) * z + theta(1, 1), 1.0};
  }
  Eigen::VectorXd thesisOrder(const Params& theta) const {  // (eta2, tau2, eta1, tau1, eta0, tau0)
    return (Eigen::VectorXd(6) << theta(0, 0), theta(0, 1), theta(1, 0), theta(1, 1), theta(2, 0), theta(2, 1))
        .finished();
  }
};

/// g20 x^2 + g02 y^2 + g11 xy + g10 x + g01 y + g00 z = 1 (4.18), fitted on the segment of
/// N = 2 half + 1 cyclic neighbours centred on index i (4.19-4.22).
struct QuadricModel {
  static constexpr int kDimension = 6;
  static constexpr int kOutputs = 1;
  static constexpr bool kSurfaceGradient = true;
  using Square = Eigen::Matrix<double, kDimension, kDimension>;
  using Params = Eigen::Matrix<double, kDimension, kOutputs>;

  int half_segment = 10;

  void moments(const Eigen::Matrix3Xd& points, Eigen::Index i, Square& a, Params& b) const {
    const Eigen::Index count = points.cols();
    a.setZero();
    b.setZero();
    for (int offset = -half_segment; offset <= half_segment; ++offset) {
      const Eigen::Vector3d p = points.col(((i + offset) % count + count) % count);
      Params phi;
      phi << p.x() * p.x(), p.y() * p.y(), p.x() * p.y(), p.x(), p.y(), p.z();  // (4.20)
      a.template selfadjointView<Eigen::Lower>().rankUpdate(phi);
      b += phi;  // Y_j = 1
    }
    a.template triangularView<Eigen::StrictlyUpper>() = a.transpose();
  }
  /// i∇F (4.24) at the centre point P_i.
  Eigen::Vector3d direction(const Params& g, const Eigen::Matrix3Xd& points, Eigen::Index i) const {
    const double x = points(0, i), y = points(1, i);
    return {2.0 * g(0) * x + g(2) * y + g(3), 2.0 * g(1) * y + g(2) * x + g(4), g(5)};
  }
  Eigen::VectorXd thesisOrder(const Params& g) const { return g; }  // (g20, g02, g11, g10, g01, g00)
};

}  // namespace sonoservo::estimation::detail
