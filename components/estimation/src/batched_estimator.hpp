#pragma once
// One estimator per contour index, batched over the L indices (METHOD 9.7: "the update can be
// vectorised over the L indices"): Theta_i and F_i^-1 live in contiguous arrays, the start-up
// sequence of METHOD 9.9 drives which kernel of least_squares.hpp runs.
#include <Eigen/StdVector>
#include <cmath>
#include <vector>

#include "local_models.hpp"
#include "sonoservo/estimation/least_squares.hpp"
#include "sonoservo/estimation/normal_estimator.hpp"

namespace sonoservo::estimation::detail {

enum class Recursion { StabilisedRls, Kalman };

template <class Model>
class BatchedEstimator final : public NormalEstimator {
  using Square = typename Model::Square;
  using Params = typename Model::Params;
  template <class T>
  using Array = std::vector<T, Eigen::aligned_allocator<T>>;

 public:
  BatchedEstimator(Method method, const EstimatorParameters& parameters, int point_count, Model model,
                   Recursion recursion)
      : method_(method), parameters_(parameters), count_(point_count), model_(model), recursion_(recursion) {
    parameters_.validate(parameterDimension(method));
    if (point_count < 1) throw InvalidParameter("normal estimator: point_count must be >= 1");
    reset();
  }

  Method method() const override { return method_; }
  int pointCount() const override { return count_; }
  const EstimatorParameters& parameters() const override { return parameters_; }

  void reset() override {
    theta_.assign(count_, Params::Zero());  // Theta[t0] = 0 (SCENARIOS 0)
    recursive_state_.assign(count_, initialRecursiveState());
    sls_information_.assign(static_cast<std::size_t>(count_) * parameters_.n_ls, Square::Zero());
    sls_moment_.assign(static_cast<std::size_t>(count_) * parameters_.n_ls, Params::Zero());
    normals_ = Eigen::Matrix3Xd::Zero(3, count_);
    directions_ = Eigen::Matrix3Xd::Zero(3, count_);
    previous_points_.resize(3, 0);
    frames_ = 0;
    repaired_ = 0;
  }

  void update(const EstimationFrame& frame) override {
    frame.validate(count_);
    const Eigen::Matrix3Xd points = frame.points_initial / parameters_.length_scale;
    const bool sls_phase = inSlsPhase();
    const bool hand_over = parameters_.start_up == StartUp::SlsThenRecursive && frames_ == parameters_.n_ls - 1;
    repaired_ = 0;
    for (Eigen::Index i = 0; i < count_; ++i) {
      Square a;
      Params b;
      model_.moments(points, i, a, b);
      const Params previous_theta = theta_[i];
      const Square previous_state = recursive_state_[i];
      if (sls_phase) {
        theta_[i] = slidingLeastSquares(i, a, b);
        if (hand_over) recursive_state_[i] = initialRecursiveState();  // METHOD 9.9 step 4
      } else {
        recursiveUpdate(i, a, b, recursion_ == Recursion::Kalman ? pointStep(points, i) : 0.0);
      }
      if (!theta_[i].allFinite() || !recursive_state_[i].allFinite()) {  // never keep NaN/inf state
        theta_[i] = previous_theta;
        recursive_state_[i] = previous_state;
        ++repaired_;
      }
      storeNormal(i, points, frame);
    }
    if (recursion_ == Recursion::Kalman) previous_points_ = points;  // only the Kalman drift uses them
    ++frames_;
  }

  void evaluate(const EstimationFrame& frame) override {
    frame.validate(count_);
    const Eigen::Matrix3Xd points = frame.points_initial / parameters_.length_scale;
    for (Eigen::Index i = 0; i < count_; ++i) storeNormal(i, points, frame);
  }

  const Eigen::Matrix3Xd& normals() const override { return normals_; }
  const Eigen::Matrix3Xd& initialFrameDirections() const override { return directions_; }
  Eigen::VectorXd parameterVector(int index) const override {
    if (index < 0 || index >= count_) throw std::out_of_range("parameterVector: index " + std::to_string(index));
    return model_.thesisOrder(theta_[index]);
  }
  long framesUsed() const override { return frames_; }
  bool warmingUp() const override { return frames_ < parameters_.n_ls; }
  int repairedPoints() const override { return repaired_; }

  double maxCovariance() const override {
    if (inSlsPhase() && parameters_.start_up != StartUp::RecursiveOnly) return 0.0;
    double worst = 0.0;
    for (const Square& state : recursive_state_) {
      const Eigen::SelfAdjointEigenSolver<Square> eigen(state, Eigen::EigenvaluesOnly);
      const double value = recursion_ == Recursion::Kalman
                               ? eigen.eigenvalues().maxCoeff()
                               : 1.0 / eigen.eigenvalues().minCoeff();  // |F| = 1/min eig F^-1
      worst = std::max(worst, value);
    }
    return worst;
  }

  bool stateFinite() const override {
    for (int i = 0; i < count_; ++i)
      if (!theta_[i].allFinite() || !recursive_state_[i].allFinite()) return false;
    return true;
  }

 private:
  bool inSlsPhase() const {
    switch (parameters_.start_up) {
      case StartUp::SlsOnly: return true;
      case StartUp::SlsThenRecursive: return frames_ < parameters_.n_ls;
      case StartUp::RecursiveOnly: return false;
    }
    return false;
  }

  // F^-1 = I / f0 for the RLS (4.8 init), P = f0 I for the Kalman filter.
  Square initialRecursiveState() const {
    return recursion_ == Recursion::Kalman ? Square(Square::Identity() * parameters_.f0)
                                           : Square(Square::Identity() / parameters_.f0);
  }

  // (4.26)-(4.30) over the window of the last n_ls frames, kept in a ring buffer of normalised
  // frame moments and summed afresh each frame (no subtraction, so no cancellation).
  Params slidingLeastSquares(Eigen::Index i, const Square& a, const Params& b) {
    const int window = parameters_.n_ls;
    const double m = slsNormalisation(a);
    const double weight = m > 0.0 ? 1.0 / (m * m) : 0.0;
    const std::size_t slot = static_cast<std::size_t>(frames_ % window);
    sls_information_[slot * count_ + i] = weight * a;
    sls_moment_[slot * count_ + i] = weight * b;
    Square gamma = Square::Zero();
    Params moment = Params::Zero();
    const long filled = std::min<long>(frames_ + 1, window);
    double age_weight = 1.0;  // beta^(k - i)
    for (long age = 0; age < filled; ++age, age_weight *= parameters_.beta) {
      const std::size_t s = static_cast<std::size_t>((frames_ - age) % window);
      gamma += age_weight * sls_information_[s * count_ + i];
      moment += age_weight * sls_moment_[s * count_ + i];
    }
    return slsSolve(gamma, moment, theta_[i], parameters_.epsilon0);
  }

  // Dimensionless distance index i's point travelled in {Ri} since the previous frame.
  double pointStep(const Eigen::Matrix3Xd& points, Eigen::Index i) const {
    return previous_points_.cols() == points.cols() ? (points.col(i) - previous_points_.col(i)).norm() : 0.0;
  }

  void recursiveUpdate(Eigen::Index i, const Square& a, const Params& b, double step) {
    if (recursion_ == Recursion::Kalman) {
      const double r = parameters_.kalman_measurement_sigma / parameters_.length_scale;
      // The local parabola's parameters drift with the distance the point slides along the
      // surface, not with time: a random walk of q per length_scale travelled. Fast servo motion
      // then forgets quickly (like RLS with beta), a still probe adds no covariance (no wind-up).
      const double q = parameters_.kalman_process_sigma * step;
      kalmanUpdate(recursive_state_[i], theta_[i], a, b, q * q, r * r, parameters_.f0);  // P <= f0 per entry
    } else {
      stabilisedRlsUpdate(recursive_state_[i], theta_[i], a, b, parameters_.beta, parameters_.effectiveBeta0());
    }
  }

  // s∇F = s_di x sRi i_dt for the lines (4.1, 4.11), sRi i∇F for the quadric (4.25); the sign
  // is free (3.3), so it is chosen with the in-plane part pointing out of the section.
  void storeNormal(Eigen::Index i, const Eigen::Matrix3Xd& points, const EstimationFrame& frame) {
    const Eigen::Vector3d direction = model_.direction(theta_[i], points, i);
    const Eigen::Vector2d t = frame.image_tangents.col(i);
    Eigen::Vector3d normal =
        Model::kSurfaceGradient
            ? Eigen::Vector3d(frame.probe_R_initial * direction)
            : Eigen::Vector3d(Eigen::Vector3d(t.x(), t.y(), 0.0).cross(frame.probe_R_initial * direction));
    if (normal.x() * t.y() - normal.y() * t.x() < 0.0) normal = -normal;  // outward = (ty, -tx)
    const double length = normal.norm();
    normals_.col(i) =
        length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::Zero();
    const double direction_length = direction.norm();
    directions_.col(i) = direction_length > 0.0 && std::isfinite(direction_length)
                             ? Eigen::Vector3d(direction / direction_length)
                             : Eigen::Vector3d::Zero();
  }

  Method method_;
  EstimatorParameters parameters_;
  int count_;
  Model model_;
  Recursion recursion_;
  Array<Params> theta_;
  Array<Square> recursive_state_;  ///< F^-1 (RLS) or the covariance P (Kalman), per index
  Array<Square> sls_information_;  ///< ring of normalised frame informations, slot-major
  Array<Params> sls_moment_;
  Eigen::Matrix3Xd normals_;
  Eigen::Matrix3Xd directions_;
  Eigen::Matrix3Xd previous_points_;  ///< dimensionless points of the last frame (Kalman drift)
  long frames_ = 0;
  int repaired_ = 0;
};

}  // namespace sonoservo::estimation::detail
