#include "sonoservo/core/motion_compensation.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sonoservo {
inline namespace core {

void MotionCompensationParameters::validate() const {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (type == Type::Kalman && (!positive(process_sigma) || !positive(measurement_sigma)))
    throw std::invalid_argument("compensation: process_sigma and measurement_sigma must be > 0");
  if (type == Type::Periodic) {
    if (!positive(period)) throw std::invalid_argument("compensation.period: must be > 0 s");
    if (harmonics < 1 || harmonics > 10) throw std::invalid_argument("compensation.harmonics: 1 .. 10");
    if (!(forgetting > 0.0 && forgetting <= 1.0)) throw std::invalid_argument("compensation.forgetting: in (0, 1]");
  }
}

MotionCompensationParameters::Type parseCompensationType(const std::string& name) {
  using Type = MotionCompensationParameters::Type;
  if (name == "none") return Type::None;
  if (name == "kalman") return Type::Kalman;
  if (name == "periodic") return Type::Periodic;
  throw std::invalid_argument("compensation: '" + name + "' is not supported (use none, kalman or periodic)");
}

std::string compensationTypeName(MotionCompensationParameters::Type type) {
  using Type = MotionCompensationParameters::Type;
  return type == Type::Kalman ? "kalman" : type == Type::Periodic ? "periodic" : "none";
}

namespace {

bool usable(const Eigen::VectorXd& v, int size) { return v.size() == size && v.allFinite(); }

// Constant-velocity Kalman filter per feature, state (d, dd/dt); the time step is the time since
// the last update (frames may be dropped).
class KalmanFeatureMotion final : public FeatureMotionEstimator {
 public:
  KalmanFeatureMotion(const MotionCompensationParameters& p, int features)
      : q_(p.process_sigma * p.process_sigma), r_(p.measurement_sigma * p.measurement_sigma), n_(features) {
    reset();
  }

  bool update(double time, const Eigen::VectorXd& z) override {
    if (!usable(z, n_) || !std::isfinite(time)) return false;
    if (!started_) {
      for (int i = 0; i < n_; ++i) {
        state_[i] = Eigen::Vector2d(z[i], 0.0);
        covariance_[i] = Eigen::Matrix2d::Identity() * r_;
        covariance_[i](1, 1) = r_ * 100.0;  // the rate is unknown
      }
      started_ = true;
      time_ = time;
      return true;
    }
    const double dt = time - time_;
    if (!(dt > 0.0)) return false;
    Eigen::Matrix2d F;
    F << 1.0, dt, 0.0, 1.0;
    Eigen::Matrix2d Q;  // white acceleration of density q
    Q << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
    Q *= q_;
    for (int i = 0; i < n_; ++i) {
      Eigen::Vector2d x = F * state_[i];
      Eigen::Matrix2d P = F * covariance_[i] * F.transpose() + Q;
      const double innovation = z[i] - x[0];
      const double s = P(0, 0) + r_;
      const Eigen::Vector2d k = P.col(0) / s;
      x += k * innovation;
      P -= k * P.row(0);
      state_[i] = x;
      covariance_[i] = 0.5 * (P + P.transpose());
    }
    time_ = time;
    return true;
  }

  Eigen::VectorXd predict(double time) const override {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(n_);
    if (!started_) return out;
    const double ahead = time - time_;
    for (int i = 0; i < n_; ++i) out[i] = state_[i][0] + ahead * state_[i][1];
    return out;
  }

  void reset() override {
    state_.assign(n_, Eigen::Vector2d::Zero());
    covariance_.assign(n_, Eigen::Matrix2d::Zero());
    started_ = false;
    time_ = 0.0;
  }
  int size() const override { return n_; }

 private:
  double q_, r_;
  int n_;
  std::vector<Eigen::Vector2d> state_;
  std::vector<Eigen::Matrix2d> covariance_;
  bool started_ = false;
  double time_ = 0.0;
};

// d_i(t) = theta_i . phi(t), phi = (1, cos wt, sin wt, ..., cos Hwt, sin Hwt), by exponentially
// weighted recursive least squares (one regressor for all features: one gain, one P).
class PeriodicFeatureMotion final : public FeatureMotionEstimator {
 public:
  PeriodicFeatureMotion(const MotionCompensationParameters& p, int features)
      : omega_(2.0 * std::numbers::pi / p.period), harmonics_(p.harmonics), forgetting_(p.forgetting), n_(features) {
    reset();
  }

  bool update(double time, const Eigen::VectorXd& z) override {
    if (!usable(z, n_) || !std::isfinite(time)) return false;
    const Eigen::VectorXd phi = basis(time - 0.5 * last_step(time));  // the rate is the period's mean
    const Eigen::VectorXd Pphi = P_ * phi;
    const double denominator = forgetting_ + phi.dot(Pphi);
    const Eigen::VectorXd gain = Pphi / denominator;
    const Eigen::RowVectorXd innovation = z.transpose() - phi.transpose() * theta_;
    theta_ += gain * innovation;
    P_ = (P_ - gain * Pphi.transpose()) / forgetting_;
    P_ = 0.5 * (P_ + P_.transpose());
    last_time_ = time;
    started_ = true;
    return true;
  }

  Eigen::VectorXd predict(double time) const override {
    if (!started_) return Eigen::VectorXd::Zero(n_);
    return theta_.transpose() * basis(time);
  }

  void reset() override {
    const int m = 1 + 2 * harmonics_;
    theta_ = Eigen::MatrixXd::Zero(m, n_);
    P_ = Eigen::MatrixXd::Identity(m, m) * 1e3;  // uninformed start
    started_ = false;
    last_time_ = 0.0;
  }
  int size() const override { return n_; }

 private:
  double last_step(double time) const { return started_ && time > last_time_ ? time - last_time_ : 0.0; }
  Eigen::VectorXd basis(double t) const {
    Eigen::VectorXd phi(1 + 2 * harmonics_);
    phi[0] = 1.0;
    for (int h = 1; h <= harmonics_; ++h) {
      phi[2 * h - 1] = std::cos(h * omega_ * t);
      phi[2 * h] = std::sin(h * omega_ * t);
    }
    return phi;
  }

  double omega_;
  int harmonics_;
  double forgetting_;
  int n_;
  Eigen::MatrixXd theta_;  ///< (1 + 2H) x n
  Eigen::MatrixXd P_;
  bool started_ = false;
  double last_time_ = 0.0;
};

}  // namespace

std::unique_ptr<FeatureMotionEstimator> makeFeatureMotionEstimator(const MotionCompensationParameters& parameters,
                                                                   int features) {
  parameters.validate();
  if (features < 1) throw std::invalid_argument("compensation: no features");
  switch (parameters.type) {
    case MotionCompensationParameters::Type::None: return nullptr;
    case MotionCompensationParameters::Type::Kalman: return std::make_unique<KalmanFeatureMotion>(parameters, features);
    case MotionCompensationParameters::Type::Periodic:
      return std::make_unique<PeriodicFeatureMotion>(parameters, features);
  }
  return nullptr;
}

}  // namespace core
}  // namespace sonoservo
