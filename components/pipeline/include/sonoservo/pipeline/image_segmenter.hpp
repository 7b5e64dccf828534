#pragma once
// Image -> section contours with identities, DDS-free: the one segmentation of the project. The
// graph's `segmentation` component, the simulated loop (`sonoservo sim`) and the mission capturing
// s* at a target pose all run it, so they see the same contours.
//   binary: OpenCV contours refined at the threshold crossing (imaging binary_segmentation),
//           resampled to `points` vertices at uniform arc length from the +X ray of the centroid;
//           a section touching the image border gives no contour;
//   snake:  one polar snake (imaging) per section, started on the first image from the seed point
//           (that section) and the exact sections of the phantom at that image's pose (the
//           others, largest first), then each tracking its section frame to frame.
// Identities (`SegmentedContour::id`, the section_id of the graph's contours): on the first image
// the section holding the seed point is 0, the others follow by decreasing area; after that each
// section keeps the id of the previous image's section whose centroid is nearest (greedy, closest
// pairs first, within that section's equivalent radius), so stacked features (METHOD 10.3) do not
// swap when two sections change their area order; a new section takes the lowest free id.
#include <opencv2/core.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/polar_snake.hpp"

namespace sonoservo::phantom {
class Phantom;
}

namespace sonoservo::pipeline {

struct SegmenterSettings {
  config::Segmentation method = config::Segmentation::Threshold;  ///< Threshold (binary) or Snake
  int sections = 1;                                               ///< ids 0 .. sections-1 are delivered
  imaging::BinarySegmentationOptions binary;  ///< binary.resample_points = vertices (0: raw polygon), arc length
  imaging::PolarSnakeOptions snake;
  std::optional<Eigen::Vector2d> seed_point;  ///< snake start / binary: this section is id 0 (probe frame, m)
  int start_points = 400;                     ///< vertices of the exact section the snake starts from
};

/// The settings for a scenario: snake for `imaging: bmode`, binary otherwise (exact contours reach
/// the graph as binary images); sections, points, snake options and seed point from the scenario.
SegmenterSettings segmenterSettingsFor(const config::Scenario& scenario);

struct SegmentedContour {
  Contour contour;       ///< probe frame, m, counter-clockwise, validated; no normals
  double quality = 0.0;  ///< in [0, 1]
  std::uint32_t id = 0;  ///< the section's identity across images (see above)
};

class ImageSegmenter {
 public:
  /// `phantom` (kept by pointer, may be null) starts the snake when there is no seed point.
  /// Throws std::invalid_argument for a snake with neither, or method None.
  ImageSegmenter(const ImageGeometry& geometry, const SegmenterSettings& settings, const phantom::Phantom* phantom);
  ~ImageSegmenter();

  /// Sections of one image by increasing id, at most `sections`, ids below `sections` (empty: no
  /// object / snake lost / snake not startable, see lastProblem()). `world_T_probe` is needed only
  /// to start the snake from the exact section. Throws imaging::InvalidImage for an image that does
  /// not match the geometry (size, type, empty).
  std::vector<SegmentedContour> segment(const cv::Mat& image, const std::optional<Pose>& world_T_probe = std::nullopt);

  /// True while a snake without a seed point waits for an image with its pose.
  bool needsPoseToStart() const;
  /// After the first image with sections: whether the seed point fell inside one of them (always
  /// true without a seed point).
  bool seedFound() const { return seed_found_; }
  const std::string& lastProblem() const { return problem_; }
  const ImageGeometry& geometry() const { return geometry_; }
  const SegmenterSettings& settings() const { return settings_; }

 private:
  struct Tracked {
    std::uint32_t id;
    Eigen::Vector2d centroid;
    double radius;  ///< sqrt(area / pi), m: the matching gate
  };
  std::vector<SegmentedContour> segmentBinary(const cv::Mat& image);
  std::vector<SegmentedContour> segmentSnake(const cv::Mat& image, const std::optional<Pose>& world_T_probe);
  std::vector<SegmentedContour> startSnakes(const cv::Mat& image, const std::optional<Pose>& world_T_probe);
  void assignIds(std::vector<SegmentedContour>& sections);

  ImageGeometry geometry_;
  SegmenterSettings settings_;
  const phantom::Phantom* phantom_;
  std::vector<std::unique_ptr<imaging::PolarSnake>> snakes_;  ///< one per section, set once started
  std::vector<Tracked> tracked_;                              ///< every section of the previous image with sections
  bool seed_found_ = true;
  std::string problem_;
};

}  // namespace sonoservo::pipeline
