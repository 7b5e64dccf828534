#include "sonoservo/imaging/fourier_contour.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

namespace sonoservo::imaging {

FourierContour::FourierContour(const Eigen::Vector2d& centre, const Eigen::VectorXd& coefficients)
    : centre_(centre), coefficients_(coefficients) {
  if (coefficients.size() < 1 || coefficients.size() % 2 == 0)
    throw std::invalid_argument("FourierContour: coefficients must be (a0, a1, b1, ..., aK, bK)");
  if (!centre.allFinite() || !coefficients.allFinite())
    throw std::invalid_argument("FourierContour: non-finite values");
}

FourierContour FourierContour::circle(const Eigen::Vector2d& centre, double radius, int harmonics) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(2 * harmonics + 1);
  c[0] = radius;
  return {centre, c};
}

Eigen::RowVectorXd FourierContour::basis(double theta, int harmonics) {
  Eigen::RowVectorXd row(2 * harmonics + 1);
  row[0] = 1.0;
  for (int k = 1; k <= harmonics; ++k) {
    row[2 * k - 1] = std::cos(k * theta);
    row[2 * k] = std::sin(k * theta);
  }
  return row;
}

double FourierContour::radius(double theta) const { return basis(theta, harmonics()).dot(coefficients_); }

double FourierContour::radiusDerivative(double theta) const {
  double d = 0.0;
  for (int k = 1; k <= harmonics(); ++k)
    d += k * (-coefficients_[2 * k - 1] * std::sin(k * theta) + coefficients_[2 * k] * std::cos(k * theta));
  return d;
}

Eigen::Vector2d FourierContour::point(double theta) const {
  return centre_ + radius(theta) * Eigen::Vector2d(std::cos(theta), std::sin(theta));
}

Eigen::Vector2d FourierContour::tangent(double theta) const {
  const Eigen::Vector2d u(std::cos(theta), std::sin(theta)), u_perp(-std::sin(theta), std::cos(theta));
  return radiusDerivative(theta) * u + radius(theta) * u_perp;
}

double FourierContour::area() const {
  return M_PI *
         (coefficients_[0] * coefficients_[0] + 0.5 * coefficients_.tail(coefficients_.size() - 1).squaredNorm());
}

Eigen::Vector2d FourierContour::centroid(int samples) const {
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  const double step = 2.0 * M_PI / samples;
  for (int i = 0; i < samples; ++i) {
    const double theta = i * step, r = radius(theta);
    moment += r * r * r * Eigen::Vector2d(std::cos(theta), std::sin(theta)) * step;
  }
  return centre_ + moment / (3.0 * area());
}

double FourierContour::minimumRadius(int samples) const {
  double r_min = radius(0.0);
  for (int i = 1; i < samples; ++i) r_min = std::min(r_min, radius(2.0 * M_PI * i / samples));
  return r_min;
}

std::vector<Eigen::Vector2d> FourierContour::samplePoints(int count) const {
  std::vector<Eigen::Vector2d> points(count);
  for (int j = 0; j < count; ++j) points[j] = point(2.0 * M_PI * j / count);
  return points;
}

std::vector<Eigen::Vector2d> FourierContour::sampleUnitTangents(int count) const {
  std::vector<Eigen::Vector2d> tangents(count);
  for (int j = 0; j < count; ++j) tangents[j] = tangent(2.0 * M_PI * j / count).normalized();
  return tangents;
}

FourierContour FourierContour::recentred(const Eigen::Vector2d& new_centre, int samples) const {
  std::vector<double> theta(samples), r(samples), w(samples, 1.0);
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d d = point(2.0 * M_PI * i / samples) - new_centre;
    theta[i] = std::atan2(d.y(), d.x());
    r[i] = d.norm();
  }
  return {new_centre, fitFourierRadius(theta, r, w, harmonics(), 0.0, {}, 0.0)};
}

Eigen::VectorXd fitFourierRadius(const std::vector<double>& theta, const std::vector<double>& radius,
                                 const std::vector<double>& weight, int harmonics, double smoothness,
                                 const Eigen::VectorXd& prior, double prior_weight) {
  const int n = 2 * harmonics + 1;
  if (theta.size() != radius.size() || theta.size() != weight.size())
    throw std::invalid_argument("fitFourierRadius: theta, radius and weight sizes differ");
  if (prior.size() != 0 && prior.size() != n) throw std::invalid_argument("fitFourierRadius: prior has the wrong size");
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < theta.size(); ++i) {
    if (weight[i] <= 0.0) continue;
    const Eigen::RowVectorXd b = FourierContour::basis(theta[i], harmonics);
    normal.noalias() += weight[i] * b.transpose() * b;
    rhs.noalias() += weight[i] * radius[i] * b.transpose();
  }
  for (int k = 1; k <= harmonics; ++k) {  // penalise curvature-like high harmonics
    const double penalty = smoothness * std::pow(static_cast<double>(k), 4);
    normal(2 * k - 1, 2 * k - 1) += penalty;
    normal(2 * k, 2 * k) += penalty;
  }
  if (prior.size() == n && prior_weight > 0.0) {
    normal.diagonal().array() += prior_weight;
    rhs += prior_weight * prior;
  }
  normal.diagonal().array() += 1e-12 * (normal.diagonal().maxCoeff() + 1e-30);  // keep LDLT definite
  return normal.ldlt().solve(rhs);
}

FourierContour fourierFromPolygon(const std::vector<Eigen::Vector2d>& points, int harmonics) {
  if (points.size() < 3) throw std::invalid_argument("fourierFromPolygon: need at least 3 points");
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("fourierFromPolygon: non-finite point");
    centre += p;
  }
  centre /= static_cast<double>(points.size());
  std::vector<double> theta, r, w;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - centre;
    theta.push_back(std::atan2(d.y(), d.x()));
    r.push_back(d.norm());
    w.push_back(1.0);
  }
  FourierContour first(centre, fitFourierRadius(theta, r, w, harmonics, 0.0, {}, 0.0));
  return first.recentred(first.centroid());  // the vertex mean is biased by uneven sampling
}

}  // namespace sonoservo::imaging
