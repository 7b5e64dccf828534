// `imaging: bmode`: B-mode images (rendered from the phantom, or resliced from a volume) with the
// polar snake tracking the section from frame to frame (issue #5 item 4).
#include "bmode_sensor.hpp"

#include "sonoservo/imaging/contour_overlay.hpp"
#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::imaging_sim {
namespace {

using sim::ConfigError;

// Refinement passes of a fresh snake on the (still) desired image, so that s* is the snake's
// converged answer on that image rather than its first guess.
constexpr int kCaptureRefinePasses = 8;
// Frame indices of captured images: apart from the loop's frames, so per-frame noise differs.
constexpr std::uint64_t kCaptureFrameBase = std::uint64_t{1} << 40;

}  // namespace

SnakeSensor::SnakeSensor(const sim::Scenario& scenario, const ImagingSettings& settings,
                         std::unique_ptr<hardware::simulated::Imager> probe)
    : scenario_(scenario), settings_(settings), probe_(std::move(probe)), snake_(probe_->geometry(), settings.snake) {
  if (!settings_.seed_point && !scenario_.hasPhantom())
    throw ConfigError("probe_image.seed_point: required with a volume and no phantom (where the snake starts)");
}

cv::Mat SnakeSensor::acquire(const Pose& world_T_probe) {
  last_image_ = probe_->image(world_T_probe, frame_++);
  last_pose_ = world_T_probe;
  return last_image_;
}

std::vector<Contour> SnakeSensor::observe(const Pose& world_T_probe) {
  const cv::Mat image = acquire(world_T_probe);
  imaging::SnakeResult r = snake_.initialised()
                               ? snake_.track(image)
                               : start(snake_, image, world_T_probe, settings_.seed_point, "probe_image.seed_point");
  if (r.status == imaging::TrackStatus::Lost) throw sim::SectionLost("snake lost the section: " + r.reason);
  return {r.contour};
}

std::vector<Contour> SnakeSensor::capture(const Pose& world_T_probe, const std::optional<Eigen::Vector2d>& seed_point) {
  const cv::Mat image = probe_->image(world_T_probe, kCaptureFrameBase + captures_++);
  imaging::PolarSnake snake(probe_->geometry(), settings_.snake);
  // The user's click on the desired image: the target's seed, else the exact section, else the
  // start image's seed.
  const std::optional<Eigen::Vector2d> seed =
      seed_point ? seed_point : (scenario_.hasPhantom() ? std::nullopt : settings_.seed_point);
  imaging::SnakeResult r = start(snake, image, world_T_probe, seed, "targets[].seed_point");
  for (int pass = 0; pass < kCaptureRefinePasses && r.tracking(); ++pass) r = snake.track(image);
  if (!r.tracking()) throw sim::SectionLost("the snake finds no section in the target image: " + r.reason);
  return {r.contour};
}

imaging::SnakeResult SnakeSensor::start(imaging::PolarSnake& snake, const cv::Mat& image, const Pose& world_T_probe,
                                        const std::optional<Eigen::Vector2d>& seed, const std::string& seed_key) {
  imaging::SnakeResult r;
  if (seed) {
    try {
      r = snake.initialiseFromSeed(image, *seed);
    } catch (const std::exception& e) {  // seed outside the image or outside the object
      throw ConfigError(seed_key + ": cannot start the segmentation there: " + e.what());
    }
  } else {
    // The exact section stands in for the user's outline in the thesis's interface (Fig. 5.15).
    std::vector<Contour> exact;
    try {
      exact = phantom::slice(scenario_.phantom, world_T_probe, {scenario_.contour_points, std::nullopt});
    } catch (const phantom::NoSection& e) {
      throw sim::SectionLost(e.what());
    }
    try {
      r = snake.initialiseFromContour(image, exact.front());
    } catch (const std::exception& e) {  // the section does not fit the image, no edges, ...
      throw sim::SectionLost(e.what());
    }
  }
  if (!r.tracking()) throw sim::SectionLost("the snake cannot start: " + r.reason);
  return r;
}

bool SnakeSensor::writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                                const std::vector<Contour>& desired, const std::string& png_path) {
  // The frame the loop just saw when asked about that pose (animation frames), else a new image.
  const bool seen = !last_image_.empty() && last_pose_.toVector() == world_T_probe.toVector();
  const cv::Mat image = seen ? last_image_ : probe_->image(world_T_probe, frame_);
  imaging::writeContourOverlayPng(png_path, image, probe_->geometry(), current, desired);
  return true;
}

}  // namespace sonoservo::imaging_sim
