#include "sonoservo/pipeline/image_segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sonoservo/core/moments.hpp"
#include "sonoservo/imaging/arc_length_resampling.hpp"
#include "sonoservo/imaging/image_checks.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::pipeline {

using config::Segmentation;

SegmenterSettings segmenterSettingsFor(const config::Scenario& s) {
  SegmenterSettings out;
  const config::SegmentationSettings& given = s.servo.segmentation;
  // Exact contours (imaging: contour) reach the graph as binary images with ramped edges.
  out.method = given.method == Segmentation::Snake ? Segmentation::Snake : Segmentation::Threshold;
  out.sections = s.servo.sections;
  out.binary.resample_points = s.servo.contour_points;
  out.start_points = s.servo.contour_points;
  out.snake = given.snake;
  out.seed_point = given.seed_point;
  out.binary.threshold = given.binary.threshold;
  out.binary.polarity = given.binary.polarity;
  out.binary.min_area_px = given.binary.min_area_px;
  out.snake.output_points = s.servo.contour_points;
  return out;
}

ImageSegmenter::ImageSegmenter(const ImageGeometry& geometry, const SegmenterSettings& settings,
                               const phantom::Phantom* phantom)
    : geometry_(geometry), settings_(settings), phantom_(phantom) {
  geometry_.validate();
  if (settings_.method == Segmentation::None)
    throw std::invalid_argument("segmentation method 'none': images need binary or snake");
  if (settings_.method == Segmentation::Snake) {
    settings_.snake.validate();
    if (!settings_.seed_point && !phantom_)
      throw std::invalid_argument("the snake needs a seed point or a phantom to start from");
    if (settings_.sections > 1 && !phantom_)
      throw std::invalid_argument("snakes for " + std::to_string(settings_.sections) +
                                  " sections start from the phantom's exact sections (a seed point starts one)");
  }
}

ImageSegmenter::~ImageSegmenter() = default;

bool ImageSegmenter::needsPoseToStart() const {
  return settings_.method == Segmentation::Snake && snakes_.empty() &&
         (!settings_.seed_point || settings_.sections > 1);
}

std::vector<SegmentedContour> ImageSegmenter::segment(const cv::Mat& image, const std::optional<Pose>& world_T_probe) {
  problem_.clear();
  imaging::requireMono8Image(image, geometry_, "segmentation");
  std::vector<SegmentedContour> found =
      settings_.method == Segmentation::Snake ? segmentSnake(image, world_T_probe) : segmentBinary(image);
  assignIds(found);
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
  std::sort(usable.begin(), usable.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  std::erase_if(usable,
                [&](const SegmentedContour& s) { return s.id >= static_cast<std::uint32_t>(settings_.sections); });
  return usable;
}

// `sections` arrive by decreasing area. The first image orders them seed first; later images
// match them to the previous image's sections (closest centroid pairs first, within the gate).
void ImageSegmenter::assignIds(std::vector<SegmentedContour>& sections) {
  if (sections.empty()) return;  // keep the last sections: a dropped frame does not reset the ids
  std::vector<Tracked> now;
  for (const auto& s : sections) {
    const Eigen::Vector3d m = areaAndFirstMoments(s.contour.points);  // m00, m10, m01 (METHOD 2)
    const Eigen::Vector2d centroid = m.x() != 0 ? Eigen::Vector2d(m.tail<2>() / m.x()) : s.contour.points.front();
    now.push_back({0, centroid, std::sqrt(std::abs(m.x()) / std::numbers::pi)});
  }
  std::vector<bool> taken_id(std::max(tracked_.size(), sections.size()) + 1, false);
  std::vector<bool> assigned(sections.size(), false);
  if (tracked_.empty()) {
    std::size_t first = 0;
    if (settings_.seed_point) {
      const auto seeded = std::find_if(sections.begin(), sections.end(), [&](const SegmentedContour& c) {
        return imaging::insidePolygon(c.contour.points, *settings_.seed_point);
      });
      seed_found_ = seeded != sections.end();
      first = seed_found_ ? static_cast<std::size_t>(seeded - sections.begin()) : 0;
    }
    now[first].id = 0;
    assigned[first] = true;
    taken_id[0] = true;
  } else {
    struct Pair {
      double distance;
      std::size_t previous, current;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < tracked_.size(); ++i)
      for (std::size_t j = 0; j < now.size(); ++j) {
        const double d = (tracked_[i].centroid - now[j].centroid).norm();
        if (d <= tracked_[i].radius) pairs.push_back({d, i, j});
      }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
    std::vector<bool> used(tracked_.size(), false);
    for (const Pair& p : pairs) {
      if (used[p.previous] || assigned[p.current]) continue;
      used[p.previous] = assigned[p.current] = true;
      now[p.current].id = tracked_[p.previous].id;
      if (now[p.current].id < taken_id.size()) taken_id[now[p.current].id] = true;
    }
  }
  // The rest, by decreasing area, take the lowest free ids.
  std::uint32_t next = 0;
  for (std::size_t j = 0; j < now.size(); ++j) {
    if (assigned[j]) continue;
    while (next < taken_id.size() && taken_id[next]) ++next;
    now[j].id = next;
    if (next < taken_id.size()) taken_id[next] = true;
    ++next;
  }
  for (std::size_t j = 0; j < sections.size(); ++j) sections[j].id = now[j].id;
  tracked_ = std::move(now);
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
  return all;  // by decreasing area
}

// The snakes start once (the user's click in the thesis's interface: the seed point, or the exact
// sections at this image's pose, as `sonoservo sim` does), one per section, then each tracks its
// own section: the identity of a section is its snake's (continuity, not area rank).
std::vector<SegmentedContour> ImageSegmenter::segmentSnake(const cv::Mat& image,
                                                           const std::optional<Pose>& world_T_probe) {
  if (snakes_.empty()) return startSnakes(image, world_T_probe);
  std::vector<SegmentedContour> out;
  for (std::size_t k = 0; k < snakes_.size(); ++k) {
    const imaging::SnakeResult r = snakes_[k]->track(image);
    if (!r.tracking()) {
      problem_ = "snake " + std::to_string(k) + ": no section (" + r.reason + ")";
      continue;
    }
    out.push_back({r.contour, r.quality});
  }
  return out;
}

std::vector<SegmentedContour> ImageSegmenter::startSnakes(const cv::Mat& image,
                                                          const std::optional<Pose>& world_T_probe) {
  std::vector<std::unique_ptr<imaging::PolarSnake>> snakes;
  std::vector<SegmentedContour> out;
  auto start = [&](auto initialise) {
    auto snake = std::make_unique<imaging::PolarSnake>(geometry_, settings_.snake);
    const imaging::SnakeResult r = initialise(*snake);
    if (!r.tracking()) throw std::runtime_error(r.reason);
    out.push_back({r.contour, r.quality});
    snakes.push_back(std::move(snake));
  };
  try {
    if (settings_.seed_point)
      start([&](imaging::PolarSnake& snake) { return snake.initialiseFromSeed(image, *settings_.seed_point); });
    if (static_cast<int>(snakes.size()) < settings_.sections) {
      if (!world_T_probe) {
        problem_ = "snake not started: no probe pose for this image";
        return {};
      }
      for (const Contour& exact : phantom::slice(*phantom_, *world_T_probe, {settings_.start_points, std::nullopt})) {
        if (static_cast<int>(snakes.size()) >= settings_.sections) break;
        if (settings_.seed_point && imaging::insidePolygon(exact.points, *settings_.seed_point)) continue;  // seeded
        start([&](imaging::PolarSnake& snake) { return snake.initialiseFromContour(image, exact); });
      }
    }
  } catch (const std::exception& e) {  // no section there, seed outside the object, ...
    problem_ = std::string("snake not started: ") + e.what();
    return {};
  }
  snakes_ = std::move(snakes);
  return out;
}

}  // namespace sonoservo::pipeline
