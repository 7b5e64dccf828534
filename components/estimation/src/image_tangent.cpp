#include "sonoservo/estimation/image_tangent.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

namespace sonoservo::estimation {

std::vector<Eigen::Vector2d> centralDifferenceTangents(const std::vector<Eigen::Vector2d>& points) {
  const std::size_t n = points.size();
  if (n < 3) throw std::invalid_argument("centralDifferenceTangents: need at least 3 points, got " + std::to_string(n));
  std::vector<Eigen::Vector2d> tangents(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d = points[(i + 1) % n] - points[(i + n - 1) % n];
    const double length = d.norm();
    tangents[i] = length > 0.0 ? Eigen::Vector2d(d / length) : Eigen::Vector2d::Zero();
  }
  return tangents;
}

FourierContour fourierSmoothedContour(const std::vector<Eigen::Vector2d>& polar_points, const Eigen::Vector2d& centre,
                                      int harmonics) {
  const int n = static_cast<int>(polar_points.size());
  if (n < 3) throw std::invalid_argument("fourierSmoothedContour: need at least 3 points, got " + std::to_string(n));
  if (harmonics < 0) throw std::invalid_argument("fourierSmoothedContour: harmonics must be >= 0");
  std::vector<double> radius(n);
  for (int i = 0; i < n; ++i) radius[i] = (polar_points[i] - centre).norm();

  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, radius);
  // Signed harmonic number of each FFT bin; the low-pass zeroes |k| > harmonics, and d/dtheta
  // multiplies bin k by i k.
  std::vector<std::complex<double>> derivative_spectrum(n);
  for (int bin = 0; bin < n; ++bin) {
    const int k = bin <= n / 2 ? bin : bin - n;
    const bool nyquist = (n % 2 == 0) && bin == n / 2;
    if (std::abs(k) > harmonics) spectrum[bin] = 0.0;
    derivative_spectrum[bin] = nyquist ? 0.0 : spectrum[bin] * std::complex<double>(0.0, k);
  }
  std::vector<std::complex<double>> smooth_radius, radius_derivative;
  fft.inv(smooth_radius, spectrum);
  fft.inv(radius_derivative, derivative_spectrum);

  FourierContour result;
  result.points.resize(n);
  result.tangents.resize(n);
  for (int i = 0; i < n; ++i) {
    const double theta = 2.0 * M_PI * i / n;
    const Eigen::Vector2d u(std::cos(theta), std::sin(theta)), u_perp(-std::sin(theta), std::cos(theta));
    const double r = smooth_radius[i].real(), dr = radius_derivative[i].real();
    result.points[i] = centre + r * u;
    result.tangents[i] = (dr * u + r * u_perp).normalized();
  }
  return result;
}

}  // namespace sonoservo::estimation
