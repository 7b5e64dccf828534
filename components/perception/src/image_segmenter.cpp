#include "sonoservo/perception/image_segmenter.hpp"

#include <algorithm>
#include <stdexcept>

#include "imaging_settings.hpp"  // components/sim/modes: probe_image settings of a scenario
#include "sonoservo/imaging/arc_length_resampling.hpp"
#include "sonoservo/imaging/image_checks.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::perception {

SegmenterSettings segmenterSettingsFor(const sim::Scenario& s) {
  SegmenterSettings out;
  out.method = s.imaging == "bmode" ? "snake" : "binary";
  out.sections = out.method == "snake" ? 1 : s.sections;
  out.binary.resample_points = s.contour_points;
  out.start_points = s.contour_points;
  if (s.imaging != "contour") {  // probe_image exists only for imaging modes
    const imaging_sim::ImagingSettings settings = imaging_sim::imagingSettingsFromYaml(s);
    out.snake = settings.snake;
    out.seed_point = settings.seed_point;
    out.binary.threshold = settings.binary.threshold;
    out.binary.polarity = settings.binary.polarity;
    out.binary.min_area_px = settings.binary.min_area_px;
  }
  out.snake.output_points = s.contour_points;
  return out;
}

ImageSegmenter::ImageSegmenter(const ImageGeometry& geometry, const SegmenterSettings& settings,
                               const phantom::Phantom* phantom)
    : geometry_(geometry), settings_(settings), phantom_(phantom) {
  geometry_.validate();
  if (settings_.method != "binary" && settings_.method != "snake")
    throw std::invalid_argument("segmentation method '" + settings_.method + "' (use binary or snake)");
  if (settings_.method == "snake") {
    settings_.snake.validate();
    if (!settings_.seed_point && !phantom_)
      throw std::invalid_argument("the snake needs a seed point or a phantom to start from");
  }
}

ImageSegmenter::~ImageSegmenter() = default;

bool ImageSegmenter::needsPoseToStart() const {
  return settings_.method == "snake" && !snake_ && !settings_.seed_point;
}

std::vector<SegmentedContour> ImageSegmenter::segment(const cv::Mat& image, const std::optional<Pose>& world_T_probe) {
  problem_.clear();
  imaging::requireMono8Image(image, geometry_, "segmentation");
  std::vector<SegmentedContour> found =
      settings_.method == "snake" ? segmentSnake(image, world_T_probe) : segmentBinary(image);
  // Never hand out a polygon the method cannot use.
  std::vector<SegmentedContour> usable;
  for (auto& s : found) {
    try {
      validateContour(s.contour);
      usable.push_back(std::move(s));
    } catch (const InvalidContour& e) {
      problem_ = std::string("section contour unusable: ") + e.what();
    }
  }
  return usable;
}

// Raw sub-pixel polygon, then `points` vertices at uniform arc length (the simulator's binary
// sensor); the section holding the seed point (if any) first.
std::vector<SegmentedContour> ImageSegmenter::segmentBinary(const cv::Mat& image) {
  imaging::BinarySegmentationOptions raw = settings_.binary;
  raw.resample_points = 0;
  std::vector<SegmentedContour> all;
  for (auto& s : imaging::segmentBinaryImage(image, geometry_, raw)) {
    if (imaging::touchesImageBorder(s.contour.points, geometry_)) {
      problem_ = "the section touches the image border (the object leaves the image)";
      return {};
    }
    if (settings_.binary.resample_points >= 3)
      s.contour.points = imaging::resampleArcLength(s.contour.points, settings_.binary.resample_points);
    all.push_back({std::move(s.contour), s.quality});
  }
  if (all.empty()) problem_ = "no object in the image";
  if (settings_.seed_point) {
    const auto seeded = std::find_if(all.begin(), all.end(), [&](const SegmentedContour& c) {
      return imaging::insidePolygon(c.contour.points, *settings_.seed_point);
    });
    if (seeded != all.end()) std::rotate(all.begin(), seeded, seeded + 1);
  }
  if (static_cast<int>(all.size()) > settings_.sections) all.resize(settings_.sections);
  return all;
}

// The snake starts once (the user's click in the thesis's interface: the seed point, or the exact
// section at this image's pose, as `sonoservo sim` does), then tracks.
std::vector<SegmentedContour> ImageSegmenter::segmentSnake(const cv::Mat& image,
                                                           const std::optional<Pose>& world_T_probe) {
  imaging::SnakeResult r;
  if (!snake_) {
    auto snake = std::make_unique<imaging::PolarSnake>(geometry_, settings_.snake);
    try {
      if (settings_.seed_point) {
        r = snake->initialiseFromSeed(image, *settings_.seed_point);
      } else if (!world_T_probe) {
        problem_ = "snake not started: no probe pose for this image";
        return {};
      } else {
        const auto exact = phantom::slice(*phantom_, *world_T_probe, {settings_.start_points, std::nullopt});
        r = snake->initialiseFromContour(image, exact.front());
      }
    } catch (const std::exception& e) {  // no section there, seed outside the object, ...
      problem_ = std::string("snake not started: ") + e.what();
      return {};
    }
    if (r.tracking()) snake_ = std::move(snake);
  } else {
    r = snake_->track(image);
  }
  if (!r.tracking()) {
    problem_ = "snake: no section (" + r.reason + ")";
    return {};
  }
  return {SegmentedContour{r.contour, r.quality}};
}

}  // namespace sonoservo::perception
