#pragma once
// Ground truth for the perception tests: the scenario's phantom, binary images of it rendered by the
// same simulated probe as the imaging component, exact sections and distances to them.
#include <cmath>
#include <memory>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/imaging/phantom_field.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::test {

inline double pointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-30), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

/// Distance from p to the closed polygon.
inline double distanceToPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  double best = INFINITY;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    best = std::min(best, pointToSegment(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return best;
}

inline double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

/// 640x480 pixels of 0.16 mm centred on the probe origin: what the imaging component picks for the
/// ellipsoid scenarios (`imaging: contour`), large enough for their sections.
inline ImageGeometry centredGeometry() {
  ImageGeometry g;
  g.spacing_x = g.spacing_y = 1.6e-4;
  g.origin = {-g.width() / 2, -g.depth() / 2};
  return g;
}

struct PhantomTruth {
  explicit PhantomTruth(const std::string& scenario_path)
      : scenario(std::make_shared<config::Scenario>(config::loadScenarioFile(scenario_path))),
        field(std::make_shared<imaging::PhantomField>(
            std::shared_ptr<const phantom::Phantom>(scenario, &scenario->world.phantom))),
        probe(field, centredGeometry()) {}

  /// The exact largest section at a pose, densely sampled, with its exact normals.
  Contour exactSection(const Pose& pose, int points = 2000) const {
    phantom::SliceOptions options;
    options.points = points;
    return phantom::slice(scenario->world.phantom, pose, options).front();
  }

  sensor_msgs::msg::dds_::Image_ imageMessage(const Pose& pose, std::uint32_t sequence,
                                              const builtin_interfaces::msg::dds_::Time_& stamp) {
    const cv::Mat pixels = probe.image(pose, sequence);
    sensor_msgs::msg::dds_::Image_ m;
    m.header().stamp(stamp);
    m.header().frame_id(graph::frameIdWithSequence(sequence));
    m.width(static_cast<uint32_t>(pixels.cols));
    m.height(static_cast<uint32_t>(pixels.rows));
    m.encoding("mono8");
    m.step(static_cast<uint32_t>(pixels.cols));
    m.data().assign(pixels.data, pixels.data + pixels.total());
    return m;
  }

  sonoservo_msgs::msg::dds_::ImageGeometry_ geometryMessage() const {
    const ImageGeometry g = probe.geometry();
    sonoservo_msgs::msg::dds_::ImageGeometry_ m;
    m.width_px(static_cast<uint32_t>(g.width_px));
    m.height_px(static_cast<uint32_t>(g.height_px));
    m.spacing_x(g.spacing_x);
    m.spacing_y(g.spacing_y);
    m.origin_x(g.origin.x());
    m.origin_y(g.origin.y());
    m.width(g.width());
    m.depth(g.depth());
    return m;
  }

  std::shared_ptr<config::Scenario> scenario;
  std::shared_ptr<imaging::PhantomField> field;
  hardware::simulated::BinaryImager probe;
};

}  // namespace sonoservo::test
