#pragma once
// Image -> section contours, DDS-free: what the `segmentation` component runs on each image, so that
// other code (the mission capturing s* at a target pose) segments images exactly as the graph does.
//   binary: OpenCV contours refined at the threshold crossing (imaging binary_segmentation),
//           resampled to `points` vertices at uniform arc length from the +X ray of the centroid
//           (the simulator's binary sensor, so the graph and `sonoservo sim` see the same contours),
//           every section by decreasing area (the seed point's first); a section touching the
//           image border gives no contour;
//   snake:  the polar snake (imaging), started on the first image from the seed point or the
//           exact section of the phantom at that image's pose, then tracking frame to frame.
#include <opencv2/core.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/polar_snake.hpp"

namespace sonoservo::phantom {
class Phantom;
}
namespace sonoservo::sim {
struct Scenario;
}

namespace sonoservo::perception {

struct SegmenterSettings {
  std::string method = "binary";              ///< "binary" or "snake"
  int sections = 1;                           ///< at most this many sections (snake: 1)
  imaging::BinarySegmentationOptions binary;  ///< binary.resample_points = vertices (0: raw polygon), arc length
  imaging::PolarSnakeOptions snake;
  std::optional<Eigen::Vector2d> seed_point;  ///< snake start / binary: this section first (probe frame, m)
  int start_points = 400;                     ///< vertices of the exact section the snake starts from
};

/// The settings the graph uses for a scenario: snake for `imaging: bmode`, binary otherwise;
/// sections and points from the scenario; snake options and seed point from its probe_image.
/// Throws sim::ConfigError (bad probe_image).
SegmenterSettings segmenterSettingsFor(const sim::Scenario& scenario);

struct SegmentedContour {
  Contour contour;       ///< probe frame, m, counter-clockwise, validated; no normals
  double quality = 0.0;  ///< in [0, 1]
};

class ImageSegmenter {
 public:
  /// `phantom` (kept by pointer, may be null) starts the snake when there is no seed point.
  /// Throws std::invalid_argument for a snake with neither.
  ImageSegmenter(const ImageGeometry& geometry, const SegmenterSettings& settings, const phantom::Phantom* phantom);
  ~ImageSegmenter();

  /// Sections of one image, largest first (empty: no object / snake lost / snake not startable, see
  /// lastProblem()). `world_T_probe` is needed only to start the snake from the exact section.
  /// Throws imaging::InvalidImage for an image that does not match the geometry (size, type, empty).
  std::vector<SegmentedContour> segment(const cv::Mat& image, const std::optional<Pose>& world_T_probe = std::nullopt);

  /// True while a snake without a seed point waits for an image with its pose.
  bool needsPoseToStart() const;
  const std::string& lastProblem() const { return problem_; }
  const ImageGeometry& geometry() const { return geometry_; }
  const SegmenterSettings& settings() const { return settings_; }

 private:
  std::vector<SegmentedContour> segmentBinary(const cv::Mat& image);
  std::vector<SegmentedContour> segmentSnake(const cv::Mat& image, const std::optional<Pose>& world_T_probe);

  ImageGeometry geometry_;
  SegmenterSettings settings_;
  const phantom::Phantom* phantom_;
  std::unique_ptr<imaging::PolarSnake> snake_;  ///< set once started
  std::string problem_;
};

}  // namespace sonoservo::perception
