// `imaging: binary`: noise-free binary images (the thesis's 5.4 object, black on white) with the
// contour extracted in every frame (binary_segmentation.hpp).
#include <algorithm>
#include <limits>

#include "bmode_sensor.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/contour_overlay.hpp"

namespace sonoservo::imaging_sim {
namespace {

using sim::ConfigError;

bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

// Puts the section holding the seed first; a seed in no section is the scenario's error.
void seedFirst(std::vector<Contour>& sections, const Eigen::Vector2d& seed, const std::string& key) {
  const auto it = std::find_if(sections.begin(), sections.end(),
                               [&](const Contour& c) { return insidePolygon(c.points, seed); });
  if (it == sections.end())
    throw ConfigError(key + ": (" + std::to_string(seed.x()) + ", " + std::to_string(seed.y()) +
                      ") m is outside every section of the image (seed outside the object)");
  std::rotate(sections.begin(), it, it + 1);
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

}  // namespace

BinarySensor::BinarySensor(const sim::Scenario& scenario, const ImagingSettings& settings,
                           std::unique_ptr<hardware::ProbeDriver> probe)
    : settings_(settings), probe_(std::move(probe)), points_(scenario.contour_points) {
  settings_.binary.resample_points = 0;  // resampled here by arc length
}

std::vector<Contour> BinarySensor::segment(const cv::Mat& image) const {
  const ImageGeometry& g = probe_->geometry();
  std::vector<Contour> sections;
  for (auto& s : imaging::segmentBinaryImage(image, g, settings_.binary)) {
    // A section cut by the image border has the border as part of its contour: its moments are
    // not the section's, so the frame is refused (the loop holds the probe still).
    for (const auto& p : s.contour.points) {
      const Eigen::Vector2d px = g.probeToPixel(p);
      if (px.x() < 1.0 || px.y() < 1.0 || px.x() > g.width_px - 2.0 || px.y() > g.height_px - 2.0)
        throw sim::SectionLost("the section touches the image border (the object leaves the image)");
    }
    sections.push_back(Contour{resampleArcLength(s.contour.points, points_), {}});
  }
  if (sections.empty()) throw sim::SectionLost("no object in the binary image");
  return sections;
}

std::vector<Contour> BinarySensor::observe(const Pose& world_T_probe) {
  last_image_ = probe_->acquire(world_T_probe, 0);
  last_pose_ = world_T_probe;
  std::vector<Contour> sections = segment(last_image_);
  if (!started_ && settings_.seed_point) seedFirst(sections, *settings_.seed_point, "probe_image.seed_point");
  started_ = true;
  return sections;
}

std::vector<Contour> BinarySensor::capture(const Pose& world_T_probe, const std::optional<Eigen::Vector2d>& seed_point) {
  std::vector<Contour> sections = segment(probe_->acquire(world_T_probe, 0));
  if (seed_point) seedFirst(sections, *seed_point, "targets[].seed_point");
  return sections;
}

bool BinarySensor::writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                                 const std::vector<Contour>& desired, const std::string& png_path) {
  const bool seen = !last_image_.empty() && last_pose_.toVector() == world_T_probe.toVector();
  imaging::writeContourOverlayPng(png_path, seen ? last_image_ : probe_->acquire(world_T_probe, 0), probe_->geometry(),
                                  current, desired);
  return true;
}

}  // namespace sonoservo::imaging_sim
