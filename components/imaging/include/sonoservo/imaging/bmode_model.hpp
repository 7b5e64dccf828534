#pragma once
// B-mode image formation from a tissue description (issue 5 item 1):
//   reflectivity = echogenicity(inside / outside / boundary band) x scatterers fixed in the tissue
//   RF-like I/Q = reflectivity convolved with the point-spread function, a lateral Gaussian times
//                 an axial Gaussian-modulated carrier (cos / sin pair)
//   envelope = |I + jQ|, attenuated with depth, optional electronic noise per frame
//   pixel = log-compressed envelope over a dynamic range.
#include <cstdint>
#include <optional>
#include <vector>
#include <opencv2/core.hpp>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/imaging/object_field.hpp"
#include "sonoservo/imaging/scatterer_field.hpp"
#include "sonoservo/imaging/section_mask.hpp"

namespace sonoservo::imaging {

struct BModeParameters {
  double inside_echogenicity = 0.3;  ///< backscatter amplitude inside the object (outside = 1 scale)
  double outside_echogenicity = 1.0;
  /// Backscatter in a band along the boundary: > outside for a bright rim, ~0 for a dark rim,
  /// none by default. (An edge-based segmentation puts the contour on the rim's inner flank.)
  std::optional<double> boundary_echogenicity;
  double boundary_width = 0.1e-3;      ///< m, half-width of that band (about one axial PSF)
  double attenuation_db_per_m = 60.0;  ///< round-trip attenuation left after TGC, dB per m of depth
  double scatterer_spacing = 0.12e-3;  ///< m, lattice of the scatterer field
  double psf_sigma_lateral = 0.35e-3;  ///< m
  double psf_sigma_axial = 0.15e-3;    ///< m
  double carrier_period = 0.3e-3;      ///< m, axial period of the RF carrier in the image (lambda/2)
  double dynamic_range_db = 50.0;      ///< log-compression range mapped to 0..255
  double gain_db = 0.0;
  double frame_noise = 0.0;    ///< electronic noise std per frame, relative to the tissue envelope
  std::uint64_t seed = 1;      ///< scatterer field and noise seed
  int lateral_decimation = 0;  ///< I/Q + compression on every d-th column after the lateral PSF (0: auto)
  SectionMaskOptions mask;     ///< how the inside mask is evaluated

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const;
};

/// Not thread-safe: it reuses internal buffers between frames (use one renderer per thread).
class BModeRenderer {
 public:
  BModeRenderer(const ImageGeometry& geometry, const BModeParameters& parameters);

  /// B-mode image (CV_8UC1, geometry size) of `field` seen from world_T_probe. frame_index only
  /// seeds the per-frame noise: the speckle is a function of the world position alone.
  cv::Mat render(const ObjectField& field, const Pose& world_T_probe, std::uint64_t frame_index = 0) const;
  /// Same from a precomputed inside mask (CV_8UC1, nonzero inside), e.g. a resliced label volume.
  cv::Mat renderFromMask(const cv::Mat& inside_mask, const Pose& world_T_probe, std::uint64_t frame_index = 0) const;

  const ImageGeometry& geometry() const { return geometry_; }
  const BModeParameters& parameters() const { return parameters_; }

 private:
  cv::Mat reflectivity(const cv::Mat& inside_mask, const Pose& world_T_probe) const;
  cv::Mat logCompressed(const cv::Mat& reflectivity, std::uint64_t frame_index) const;
  double calibrateReferenceEnvelope() const;
  cv::Mat decimateColumns(const cv::Mat& full) const;
  cv::Mat restoreColumns(const cv::Mat& coarse) const;

  ImageGeometry geometry_;
  ImageGeometry work_geometry_;  ///< geometry_ with every decimation_-th column
  int decimation_ = 1;
  BModeParameters parameters_;
  ScattererField scatterers_;
  cv::Mat lateral_kernel_, axial_cos_kernel_, axial_sin_kernel_, unit_kernel_;
  float log_slope_ = 1.0F;         ///< grey levels per unit of log2(I² + Q²)
  std::vector<float> row_offset_;  ///< per row: attenuation, reference level, gain, range
  cv::Mat boundary_element_;
  double reference_envelope_ = 1.0;  ///< mean envelope of unit-echogenicity tissue
  struct Scratch {
    cv::Mat echo, band, scatter, reflectivity, lateral_full, coarse, lateral, in_phase, quadrature, noise;
  };
  mutable Scratch scratch_;
};

}  // namespace sonoservo::imaging
