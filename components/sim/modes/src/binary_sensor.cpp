// `imaging: binary`: noise-free binary images (the thesis's 5.4 object, black on white) with the
// contour extracted in every frame (binary_segmentation.hpp).
#include <algorithm>
#include <limits>

#include "bmode_sensor.hpp"
#include "sonoservo/imaging/arc_length_resampling.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/contour_overlay.hpp"

namespace sonoservo::imaging_sim {
namespace {

using sim::ConfigError;

// Puts the section holding the seed first; a seed in no section is the scenario's error.
void seedFirst(std::vector<Contour>& sections, const Eigen::Vector2d& seed, const std::string& key) {
  const auto it = std::find_if(sections.begin(), sections.end(),
                               [&](const Contour& c) { return imaging::insidePolygon(c.points, seed); });
  if (it == sections.end())
    throw ConfigError(key + ": (" + std::to_string(seed.x()) + ", " + std::to_string(seed.y()) +
                      ") m is outside every section of the image (seed outside the object)");
  std::rotate(sections.begin(), it, it + 1);
}

}  // namespace

BinarySensor::BinarySensor(const sim::Scenario& scenario, const ImagingSettings& settings,
                           std::unique_ptr<hardware::simulated::Imager> probe)
    : settings_(settings), probe_(std::move(probe)), points_(scenario.contour_points) {
  settings_.binary.resample_points = 0;  // resampled here by arc length
}

std::vector<Contour> BinarySensor::segment(const cv::Mat& image) const {
  const ImageGeometry& g = probe_->geometry();
  std::vector<Contour> sections;
  for (auto& s : imaging::segmentBinaryImage(image, g, settings_.binary)) {
    // A section cut by the image border has the border as part of its contour: its moments are
    // not the section's, so the frame is refused (the loop holds the probe still).
    if (imaging::touchesImageBorder(s.contour.points, g))
      throw sim::SectionLost("the section touches the image border (the object leaves the image)");
    sections.push_back(Contour{imaging::resampleArcLength(s.contour.points, points_), {}});
  }
  if (sections.empty()) throw sim::SectionLost("no object in the binary image");
  return sections;
}

std::vector<Contour> BinarySensor::observe(const Pose& world_T_probe) {
  last_image_ = probe_->image(world_T_probe, 0);
  last_pose_ = world_T_probe;
  std::vector<Contour> sections = segment(last_image_);
  if (!started_ && settings_.seed_point) seedFirst(sections, *settings_.seed_point, "probe_image.seed_point");
  started_ = true;
  return sections;
}

std::vector<Contour> BinarySensor::capture(const Pose& world_T_probe,
                                           const std::optional<Eigen::Vector2d>& seed_point) {
  std::vector<Contour> sections = segment(probe_->image(world_T_probe, 0));
  if (seed_point) seedFirst(sections, *seed_point, "targets[].seed_point");
  return sections;
}

bool BinarySensor::writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                                 const std::vector<Contour>& desired, const std::string& png_path) {
  const bool seen = !last_image_.empty() && last_pose_.toVector() == world_T_probe.toVector();
  imaging::writeContourOverlayPng(png_path, seen ? last_image_ : probe_->image(world_T_probe, 0), probe_->geometry(),
                                  current, desired);
  return true;
}

}  // namespace sonoservo::imaging_sim
