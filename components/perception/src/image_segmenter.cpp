#include "sonoservo/perception/image_segmenter.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "imaging_settings.hpp"  // components/sim/modes: probe_image settings of a scenario
#include "sonoservo/imaging/image_checks.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::perception {

namespace {

// The next two are the simulator's binary sensor's (components/sim/modes/src/binary_sensor.cpp,
// internal there), kept identical so that the graph and `sonoservo sim` see the same contours.
bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

// L points at uniform arc length along the closed polygon, P_0 where the +X ray from the centroid
// leaves the section (outermost crossing), counter-clockwise: the slicer's sampling (METHOD 9.2).
// Uniform polar angles would not do: sections of the asymmetric object are not star-shaped about
// their centroid, and the farthest crossing of a ray then jumps between lobes from frame to frame.
std::vector<Eigen::Vector2d> resampleArcLength(const std::vector<Eigen::Vector2d>& polygon, int count) {
  const std::size_t n = polygon.size();
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = polygon[i], &b = polygon[(i + 1) % n];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area2 += cross;
    centroid += cross * (a + b);
  }
  centroid /= 3.0 * area2;
  // Start: the edge crossed by the +X ray farthest from the centroid.
  std::size_t start_edge = 0;
  double start_t = 0, best_x = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = polygon[i], &b = polygon[(i + 1) % n];
    if ((a.y() > centroid.y()) == (b.y() > centroid.y())) continue;
    const double t = (centroid.y() - a.y()) / (b.y() - a.y());
    const double x = a.x() + t * (b.x() - a.x());
    if (x > centroid.x() && x > best_x) best_x = x, start_edge = i, start_t = t;
  }
  // The polygon from the start point around to it again, then equal steps along it.
  std::vector<Eigen::Vector2d> ring;
  ring.push_back(polygon[start_edge] + start_t * (polygon[(start_edge + 1) % n] - polygon[start_edge]));
  for (std::size_t k = 1; k <= n; ++k) ring.push_back(polygon[(start_edge + k) % n]);
  ring.push_back(ring.front());
  std::vector<double> length(ring.size(), 0.0);
  for (std::size_t i = 1; i < ring.size(); ++i) length[i] = length[i - 1] + (ring[i] - ring[i - 1]).norm();
  std::vector<Eigen::Vector2d> out;
  out.reserve(count);
  std::size_t seg = 1;
  for (int k = 0; k < count; ++k) {
    const double s = length.back() * k / count;
    while (seg + 1 < ring.size() && length[seg] < s) ++seg;
    const double span = length[seg] - length[seg - 1];
    const double t = span > 0 ? (s - length[seg - 1]) / span : 0.0;
    out.push_back(ring[seg - 1] + t * (ring[seg] - ring[seg - 1]));
  }
  return out;
}


/// A section cut by the image border has the border in its contour, so its moments are not the
/// section's: such a frame gives no contour (the servo then holds still), as in the simulator.
bool touchesBorder(const std::vector<Eigen::Vector2d>& points, const ImageGeometry& g) {
  for (const auto& p : points) {
    const Eigen::Vector2d px = g.probeToPixel(p);
    if (px.x() < 1.0 || px.y() < 1.0 || px.x() > g.width_px - 2.0 || px.y() > g.height_px - 2.0) return true;
  }
  return false;
}

}  // namespace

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

bool ImageSegmenter::needsPoseToStart() const { return settings_.method == "snake" && !snake_ && !settings_.seed_point; }

std::vector<SegmentedContour> ImageSegmenter::segment(const cv::Mat& image, const std::optional<Pose>& world_T_probe) {
  problem_.clear();
  imaging::requireMono8Image(image, geometry_, "segmentation");
  std::vector<SegmentedContour> found = settings_.method == "snake" ? segmentSnake(image, world_T_probe) : segmentBinary(image);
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
    if (touchesBorder(s.contour.points, geometry_)) {
      problem_ = "the section touches the image border (the object leaves the image)";
      return {};
    }
    if (settings_.binary.resample_points >= 3)
      s.contour.points = resampleArcLength(s.contour.points, settings_.binary.resample_points);
    all.push_back({std::move(s.contour), s.quality});
  }
  if (all.empty()) problem_ = "no object in the image";
  if (settings_.seed_point) {
    const auto seeded = std::find_if(all.begin(), all.end(),
                                     [&](const SegmentedContour& c) { return insidePolygon(c.contour.points, *settings_.seed_point); });
    if (seeded != all.end()) std::rotate(all.begin(), seeded, seeded + 1);
  }
  if (static_cast<int>(all.size()) > settings_.sections) all.resize(settings_.sections);
  return all;
}

// The snake starts once (the user's click in the thesis's interface: the seed point, or the exact
// section at this image's pose, as `sonoservo sim` does), then tracks.
std::vector<SegmentedContour> ImageSegmenter::segmentSnake(const cv::Mat& image, const std::optional<Pose>& world_T_probe) {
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
