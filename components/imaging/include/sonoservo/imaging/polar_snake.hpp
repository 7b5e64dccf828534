#pragma once
// Polar active contour that tracks a section from frame to frame in B-mode images (METHOD 10.1,
// the thesis's reference [21]): r(θ) is a low-order Fourier series about the section centroid
// (fourier_contour.hpp), fit by robust regularised least squares to step-edge evidence found along
// rays of a Gaussian-smoothed image, and warm-started from the previous frame.
// Edge evidence on a ray: the difference between the mean grey level just outside and just inside a
// candidate radius, in units of the speckle's grey-level spread (median over the search of the
// windows' standard deviation), so the threshold does not depend on gain or dynamic range. One edge
// per ray is chosen by dynamic programming over the rays (edge score minus a slope penalty). Loss of track (few rays
// see an edge, the section leaves the image, its area jumps, the contrast-to-noise ratio between bands inside and
// outside collapses) is reported in the result instead of a contour.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/fourier_contour.hpp"

namespace sonoservo::imaging {

struct PolarSnakeOptions {
  int harmonics = 6;                ///< K of r(θ)
  int rays = 96;                    ///< edge-search rays per pass
  int output_points = 400;          ///< L contour points (METHOD 9.2)
  int passes = 3;                   ///< search/fit passes per frame, the band halving each time
  double search_band = 2.5e-3;      ///< m, ± radial search about the previous contour (first pass)
  double smoothing_sigma = 0.5e-3;  ///< m, Gaussian pre-smoothing against speckle
  double edge_window = 1.0e-3;      ///< m, length of the inside / outside averaging windows on a ray
  double min_edge_score = 2.0;      ///< edge score a ray needs to count (see header comment)
  double slope_penalty = 1.0;       ///< cost of (dr/ds)² between neighbouring rays in the edge search
  double smoothness = 1e-4;         ///< weight of Σ k⁴ (a_k² + b_k²), m² units of the data term
  double temporal_weight = 2.0;     ///< pull toward the previous frame's coefficients (per ray weight units)
  double outlier_threshold = 3.0;   ///< residuals beyond this many robust sigmas are dropped
  ObjectPolarity polarity = ObjectPolarity::Auto;  ///< Dark: hypoechoic object; Auto: decided at start
  double seed_search_radius = 20e-3;               ///< m, how far rays from a seed look for the boundary
  double min_contrast = 1.5;          ///< contrast-to-noise ratio across the contour below which track is lost
  double min_valid_fraction = 0.5;    ///< below this fraction of rays with an edge the track is lost
  double max_outside_fraction = 0.1;  ///< rays running off the image (or contour outside it) allowed before loss
  double max_area_ratio = 1.6;        ///< frame-to-frame area change (either way) beyond which track is lost
  double min_radius = 0.5e-3;         ///< m, smaller sections are rejected (METHOD 12.3)

  void validate() const;  ///< throws std::invalid_argument naming the bad option
};

enum class TrackStatus { Tracking, Lost };

struct SnakeResult {
  TrackStatus status = TrackStatus::Lost;
  std::string reason;                     ///< why the track is lost (empty while tracking)
  Contour contour;                        ///< L points, probe frame (m), CCW, P1 on +X from the centre
  std::vector<Eigen::Vector2d> tangents;  ///< unit dP/dθ per point, analytic (METHOD 9.10)
  FourierContour model;                   ///< the fitted r(θ)
  double quality = 0.0;                   ///< in [0, 1]: valid-ray fraction x min(1, contrast / (3 min_contrast))
  double contrast = 0.0;                  ///< contrast-to-noise ratio between bands inside and outside the contour
  double valid_fraction = 0.0;            ///< rays that found an edge
  bool tracking() const { return status == TrackStatus::Tracking; }
};

class PolarSnake {
 public:
  explicit PolarSnake(const ImageGeometry& geometry, const PolarSnakeOptions& options = {});

  /// Finds the section around a seed point (probe frame, m). Throws SegmentationError if the seed
  /// is outside the image or no closed boundary surrounds it (seed outside the object), InvalidImage
  /// for a bad image.
  SnakeResult initialiseFromSeed(const cv::Mat& image, const Eigen::Vector2d& seed);
  /// Starts from a given contour (probe frame, m, star-shaped about its centroid) and refines it on
  /// the image. Throws InvalidContour / SegmentationError / InvalidImage.
  SnakeResult initialiseFromContour(const cv::Mat& image, const Contour& contour);
  /// Next frame. Throws std::logic_error if not initialised. When the result is Lost the snake keeps
  /// its last good state, so a later frame may be tracked again.
  SnakeResult track(const cv::Mat& image);

  bool initialised() const { return model_.has_value(); }
  ObjectPolarity polarity() const { return polarity_; }
  const ImageGeometry& geometry() const { return geometry_; }
  const PolarSnakeOptions& options() const { return options_; }

 private:
  struct RayEdges;
  class SmoothedImage;

  enum class EdgeChoice { NearPrior, Anywhere };
  RayEdges searchEdges(const SmoothedImage& image, const FourierContour& model, double band, int polarity_sign,
                       EdgeChoice choice) const;
  std::optional<FourierContour> fitToEdges(const RayEdges& edges, const FourierContour& model, bool use_prior) const;
  SnakeResult refine(const cv::Mat& image, FourierContour model, bool first_frame);
  SnakeResult lost(const std::string& reason, double valid_fraction) const;
  double outsideFraction(const FourierContour& model) const;
  double regionContrast(const SmoothedImage& image, const FourierContour& model) const;

  ImageGeometry geometry_;
  PolarSnakeOptions options_;
  ObjectPolarity polarity_ = ObjectPolarity::Auto;
  std::optional<FourierContour> model_;
};

}  // namespace sonoservo::imaging
