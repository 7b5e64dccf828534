#include "sonoservo/imaging/bmode_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/image_plane.hpp"

namespace sonoservo::imaging {
namespace {

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("B-mode parameters: ") + name + " must be positive and finite");
}
void requireNonNegative(double value, const char* name) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("B-mode parameters: ") + name + " must be non-negative and finite");
}

/// Gaussian taps over +-3 sigma (sigma in pixels), optionally modulated by cos or sin of the carrier.
cv::Mat psfKernel(double sigma_px, double carrier_period_px, int phase /*0: none, 1: cos, 2: sin*/) {
  const int half = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_px)));
  cv::Mat k(2 * half + 1, 1, CV_32F);
  for (int i = -half; i <= half; ++i) {
    const double g = std::exp(-0.5 * i * i / (sigma_px * sigma_px));
    const double w = 2.0 * M_PI * i / carrier_period_px;
    k.at<float>(i + half) = static_cast<float>(phase == 0 ? g : phase == 1 ? g * std::cos(w) : g * std::sin(w));
  }
  return k;
}

std::uint64_t frameSeed(std::uint64_t seed, std::uint64_t frame) {
  return seed * 0x9E3779B97F4A7C15ULL ^ (frame + 0x632BE59BD9B4E019ULL);
}

}  // namespace

void BModeParameters::validate() const {
  requireNonNegative(inside_echogenicity, "inside_echogenicity");
  requireNonNegative(outside_echogenicity, "outside_echogenicity");
  if (boundary_echogenicity) requireNonNegative(*boundary_echogenicity, "boundary_echogenicity");
  requirePositive(boundary_width, "boundary_width");
  requireNonNegative(attenuation_db_per_m, "attenuation_db_per_m");
  requirePositive(scatterer_spacing, "scatterer_spacing");
  requirePositive(psf_sigma_lateral, "psf_sigma_lateral");
  requirePositive(psf_sigma_axial, "psf_sigma_axial");
  requirePositive(carrier_period, "carrier_period");
  requirePositive(dynamic_range_db, "dynamic_range_db");
  if (!std::isfinite(gain_db)) throw std::invalid_argument("B-mode parameters: gain_db must be finite");
  requireNonNegative(frame_noise, "frame_noise");
  if (lateral_decimation < 0 || lateral_decimation > 16)
    throw std::invalid_argument("B-mode parameters: lateral_decimation must be in 0..16 (0: automatic)");
  if (mask.block_px < 1) throw std::invalid_argument("B-mode parameters: mask.block_px must be at least 1");
}

BModeRenderer::BModeRenderer(const ImageGeometry& geometry, const BModeParameters& parameters)
    : geometry_(geometry), parameters_(parameters), scatterers_(parameters.scatterer_spacing, parameters.seed) {
  geometry_.validate();
  parameters_.validate();
  // The lateral PSF is several pixels wide, so once it is applied the image is band-limited
  // laterally: the axial I/Q filtering and compression run on every d-th column (d = decimation_)
  // and the result is interpolated back. The scatterers are still sampled at every pixel, so the
  // speckle follows sub-column probe motion.
  decimation_ =
      parameters_.lateral_decimation > 0
          ? parameters_.lateral_decimation
          : std::max(1, static_cast<int>(std::floor(parameters_.psf_sigma_lateral / (1.5 * geometry_.spacing_x))));
  work_geometry_ = geometry_;
  work_geometry_.width_px = (geometry_.width_px - 1) / decimation_ + 1;
  work_geometry_.spacing_x = geometry_.spacing_x * decimation_;
  lateral_kernel_ = psfKernel(parameters_.psf_sigma_lateral / geometry_.spacing_x, 1.0, 0);
  const double carrier_px = parameters_.carrier_period / geometry_.spacing_y;
  axial_cos_kernel_ = psfKernel(parameters_.psf_sigma_axial / geometry_.spacing_y, carrier_px, 1);
  axial_sin_kernel_ = psfKernel(parameters_.psf_sigma_axial / geometry_.spacing_y, carrier_px, 2);
  unit_kernel_ = cv::Mat::ones(1, 1, CV_32F);
  const int band_px = std::max(1, static_cast<int>(std::lround(parameters_.boundary_width / geometry_.spacing_x)));
  boundary_element_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * band_px + 1, 2 * band_px + 1));
  reference_envelope_ = calibrateReferenceEnvelope();
  // pixel = 255/DR (20 log10(env g_row / reference) + gain + DR - headroom), tissue `headroom` below
  // white so bright rims do not all saturate; with log2(env) = ½ log2(I² + Q²).
  constexpr double kHeadroomDb = 10.0;
  const double grey_per_db = 255.0 / parameters_.dynamic_range_db;
  log_slope_ = static_cast<float>(grey_per_db * 20.0 * std::log10(2.0) * 0.5);
  row_offset_.resize(geometry_.height_px);
  for (int r = 0; r < geometry_.height_px; ++r) {
    const double depth = std::max(0.0, geometry_.pixelToProbe(0, r).y());
    row_offset_[r] = static_cast<float>(grey_per_db * (-parameters_.attenuation_db_per_m * depth -
                                                       20.0 * std::log10(reference_envelope_) + parameters_.gain_db +
                                                       parameters_.dynamic_range_db - kHeadroomDb));
  }
}

cv::Mat BModeRenderer::reflectivity(const cv::Mat& inside_mask, const Pose& world_T_probe) const {
  const auto& p = parameters_;
  cv::Mat& echo = scratch_.echo;  // scratch buffers: no page faults from fresh allocations per frame
  inside_mask.convertTo(echo, CV_32F, (p.inside_echogenicity - p.outside_echogenicity) / 255.0, p.outside_echogenicity);
  if (p.boundary_echogenicity) {
    cv::Mat& band = scratch_.band;
    cv::morphologyEx(inside_mask, band, cv::MORPH_GRADIENT, boundary_element_);
    echo.setTo(static_cast<float>(*p.boundary_echogenicity), band);
  }
  // Scatterer amplitudes at each pixel's world point, one row at a time (METHOD 1.1 pixel -> world).
  const ImagePlane plane(world_T_probe, geometry_);
  cv::Mat& scatter = scratch_.scatter;
  scatter.create(geometry_.height_px, geometry_.width_px, CV_32F);
  for (int r = 0; r < geometry_.height_px; ++r)
    scatterers_.sampleLine(plane.rowStart(r), plane.column_step, geometry_.width_px, scatter.ptr<float>(r));
  cv::multiply(echo, scatter, scratch_.reflectivity);
  return scratch_.reflectivity;
}

cv::Mat BModeRenderer::decimateColumns(const cv::Mat& full) const {
  if (decimation_ == 1) return full;
  // Full column d*c becomes column c (the input is already low-passed by the lateral PSF).
  const int d = decimation_;
  cv::Mat& coarse = scratch_.coarse;
  coarse.create(full.rows, work_geometry_.width_px, CV_32F);
  for (int r = 0; r < full.rows; ++r) {
    const float* in = full.ptr<float>(r);
    float* out = coarse.ptr<float>(r);
    for (int c = 0; c < coarse.cols; ++c) out[c] = in[c * d];
  }
  return coarse;
}

cv::Mat BModeRenderer::restoreColumns(const cv::Mat& coarse) const {
  if (decimation_ == 1) return coarse;
  // Full column c samples coarse column c / d (linear interpolation).
  const cv::Mat to_coarse = (cv::Mat_<double>(2, 3) << 1.0 / decimation_, 0, 0, 0, 1, 0);
  cv::Mat full;
  cv::warpAffine(coarse, full, to_coarse, cv::Size(geometry_.width_px, geometry_.height_px),
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return full;
}

/// log2 to about 0.01 (0.06 dB): exponent plus a quadratic on the mantissa; vectorises, unlike std::log.
inline float fastLog2(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, 4);
  const float exponent = static_cast<float>(static_cast<int>(bits >> 23) - 127);
  bits = (bits & 0x007FFFFFU) | 0x3F800000U;
  float m;
  std::memcpy(&m, &bits, 4);  // mantissa in [1, 2)
  return exponent + (-0.34484843F * m + 2.02466578F) * m - 0.67487759F;
}

cv::Mat BModeRenderer::logCompressed(const cv::Mat& reflect, std::uint64_t frame_index) const {
  cv::Mat &lateral = scratch_.lateral, &in_phase = scratch_.in_phase, &quadrature = scratch_.quadrature;
  cv::filter2D(reflect, scratch_.lateral_full, CV_32F, lateral_kernel_.t(), cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  lateral = decimateColumns(scratch_.lateral_full);
  cv::filter2D(lateral, in_phase, CV_32F, axial_cos_kernel_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  cv::filter2D(lateral, quadrature, CV_32F, axial_sin_kernel_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  if (parameters_.frame_noise > 0.0) {  // electronic noise on I and Q, drawn anew for each frame
    cv::RNG rng(frameSeed(parameters_.seed, frame_index));
    const double sigma = parameters_.frame_noise * reference_envelope_ / std::sqrt(2.0);
    cv::Mat& noise = scratch_.noise;
    noise.create(in_phase.size(), CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
    in_phase += noise;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
    quadrature += noise;
  }
  // pixel = slope * log2(I² + Q²) + row_offset: envelope |I + jQ|, depth attenuation and log
  // compression folded into one pass (see the constructor for the constants).
  cv::Mat out(in_phase.size(), CV_8UC1);
  const float floor = static_cast<float>(1e-12 * reference_envelope_ * reference_envelope_);
  for (int r = 0; r < out.rows; ++r) {
    const float* i_row = in_phase.ptr<float>(r);
    const float* q_row = quadrature.ptr<float>(r);
    unsigned char* o = out.ptr<unsigned char>(r);
    const float offset = row_offset_[r];
    for (int c = 0; c < out.cols; ++c) {
      const float v = log_slope_ * fastLog2(i_row[c] * i_row[c] + q_row[c] * q_row[c] + floor) + offset;
      o[c] = static_cast<unsigned char>(std::clamp(v + 0.5F, 0.0F, 255.0F));
    }
  }
  return out;
}

double BModeRenderer::calibrateReferenceEnvelope() const {
  // Mean envelope of homogeneous unit-echogenicity tissue, so that log compression puts tissue at a
  // fixed grey level whatever the PSF and lattice sizes.
  cv::Mat patch(std::min(geometry_.height_px, 128), std::min(geometry_.width_px, 128), CV_32F);
  const ImagePlane plane(Pose::identity(), geometry_);
  for (int r = 0; r < patch.rows; ++r)
    scatterers_.sampleLine(plane.rowStart(r) + Eigen::Vector3d(0.5, 0.5, 0.5), plane.column_step, patch.cols,
                           patch.ptr<float>(r));
  cv::Mat lateral, in_phase, quadrature, env;
  cv::sepFilter2D(patch, lateral, CV_32F, lateral_kernel_.t(), unit_kernel_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  cv::sepFilter2D(lateral, in_phase, CV_32F, unit_kernel_, axial_cos_kernel_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  cv::sepFilter2D(lateral, quadrature, CV_32F, unit_kernel_, axial_sin_kernel_, cv::Point(-1, -1), 0,
                  cv::BORDER_REFLECT);
  cv::magnitude(in_phase, quadrature, env);
  const double mean = cv::mean(env)[0];
  return mean > 0.0 ? mean : 1.0;
}

cv::Mat BModeRenderer::render(const ObjectField& field, const Pose& world_T_probe, std::uint64_t frame_index) const {
  if (!world_T_probe.allFinite()) throw std::invalid_argument("B-mode render: probe pose is not finite");
  return renderFromMask(sectionMask(field, world_T_probe, geometry_, parameters_.mask), world_T_probe, frame_index);
}

cv::Mat BModeRenderer::renderFromMask(const cv::Mat& inside_mask, const Pose& world_T_probe,
                                      std::uint64_t frame_index) const {
  if (!world_T_probe.allFinite()) throw std::invalid_argument("B-mode render: probe pose is not finite");
  if (inside_mask.type() != CV_8UC1 || inside_mask.cols != geometry_.width_px ||
      inside_mask.rows != geometry_.height_px)
    throw InvalidImage("B-mode render: the inside mask must be CV_8UC1 of the geometry's size");
  cv::Mat binary;
  cv::compare(inside_mask, 0, binary, cv::CMP_GT);  // any nonzero label -> 255
  return restoreColumns(logCompressed(reflectivity(binary, world_T_probe), frame_index));
}

}  // namespace sonoservo::imaging
