// `imaging: bmode | binary` in the simulator: the world's imager and the pipeline's segmentation.
#include "image_sensor.hpp"

#include "sonoservo/hardware/simulated/world_imager.hpp"
#include "sonoservo/imaging/contour_overlay.hpp"
#include "sonoservo/pipeline/scenario_target.hpp"

namespace sonoservo::imaging_sim {
namespace {

using config::ConfigError;
using config::Segmentation;

std::vector<Contour> contoursOf(std::vector<pipeline::SegmentedContour> found) {
  std::vector<Contour> out;
  for (auto& s : found) out.push_back(std::move(s.contour));
  return out;
}

std::string seedText(const Eigen::Vector2d& seed) {
  return "(" + std::to_string(seed.x()) + ", " + std::to_string(seed.y()) + ") m";
}

pipeline::SegmenterSettings checkedSettings(const config::Scenario& scenario) {
  pipeline::SegmenterSettings s = pipeline::segmenterSettingsFor(scenario);
  if (s.method == Segmentation::Snake && !s.seed_point && !scenario.world.hasPhantom())
    throw ConfigError("probe_image.seed_point: required with a volume and no phantom (where the snake starts)");
  return s;
}

}  // namespace

ImageSensor::ImageSensor(const config::Scenario& scenario, std::unique_ptr<hardware::simulated::Imager> probe,
                         std::shared_ptr<double> clock)
    : scenario_(scenario),
      probe_(std::move(probe)),
      clock_(std::move(clock)),
      segmenter_(probe_->geometry(), checkedSettings(scenario),
                 scenario.world.hasPhantom() ? &scenario.world.phantom : nullptr) {}

std::vector<Contour> ImageSensor::observe(const Pose& world_T_probe) {
  last_image_ = probe_->image(world_T_probe, frame_++);
  last_pose_ = world_T_probe;
  // The pose only places the snake's first start on the exact section: that of the object as it is.
  std::vector<pipeline::SegmentedContour> found =
      segmenter_.segment(last_image_, scenario_.world.motion.objectView(world_T_probe, *clock_));
  const bool first = !started_;
  if (!found.empty()) started_ = true;
  // A seed that starts nothing is the scenario's error (the user clicked outside the object).
  const pipeline::SegmenterSettings& settings = segmenter_.settings();
  if (first && settings.seed_point && !found.empty() && !segmenter_.seedFound())
    throw ConfigError("probe_image.seed_point: " + seedText(*settings.seed_point) +
                      " is outside every section of the image (seed outside the object)");
  if (first && settings.seed_point && found.empty() && settings.method == Segmentation::Snake)
    throw ConfigError("probe_image.seed_point: " + seedText(*settings.seed_point) +
                      ": cannot start the segmentation there: " + segmenter_.lastProblem());
  if (found.empty()) throw sim::SectionLost(segmenter_.lastProblem());
  return contoursOf(std::move(found));
}

std::vector<Contour> ImageSensor::capture(const Pose& world_T_probe, const std::optional<Eigen::Vector2d>& seed_point) {
  const cv::Mat image = probe_->image(world_T_probe, hardware::simulated::captureFrameIndex(captures_++));
  try {
    return pipeline::segmentDesiredImage(scenario_, image, probe_->geometry(), world_T_probe, seed_point);
  } catch (const std::runtime_error& e) {  // nothing found (a bad seed is a ConfigError: passes)
    throw sim::SectionLost(e.what());
  }
}

bool ImageSensor::writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                                const std::vector<Contour>& desired, const std::string& png_path) {
  // The frame the loop just saw when asked about that pose (animation frames), else a new image.
  const bool seen = !last_image_.empty() && last_pose_.toVector() == world_T_probe.toVector();
  const cv::Mat image = seen ? last_image_ : probe_->image(world_T_probe, frame_);
  imaging::writeContourOverlayPng(png_path, image, probe_->geometry(), current, desired);
  return true;
}

}  // namespace sonoservo::imaging_sim
