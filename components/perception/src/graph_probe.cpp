#include "sonoservo/perception/graph_probe.hpp"

#include <cmath>

#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/hardware/simulated/coupled_imager.hpp"
#include "sonoservo/hardware/simulated/world_imager.hpp"
#include "sonoservo/imaging/anti_aliased_section.hpp"
#include "sonoservo/imaging/phantom_field.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/config/scenario.hpp"

namespace sonoservo::perception {

ImageGeometry geometryFittingTheSections(const config::Scenario& s) {
  double half_x = 0, half_y = 0;
  std::vector<Pose> poses{s.world.start_pose};
  for (const auto& t : s.targets) poses.push_back(t.pose);
  for (const Pose& pose : poses) {
    try {
      for (const Contour& c : phantom::slice(s.world.phantom, pose))
        for (const auto& p : c.points) {
          half_x = std::max(half_x, std::abs(p.x()));
          half_y = std::max(half_y, std::abs(p.y()));
        }
    } catch (const phantom::NoSection&) {  // the components report missing sections at run time
    }
  }
  ImageGeometry g;
  const double needed = std::max(half_x / (0.75 * g.width_px / 2), half_y / (0.75 * g.height_px / 2));
  const double spacing = std::max(1e-4, std::ceil(needed / 1e-5) * 1e-5);
  g.spacing_x = g.spacing_y = spacing;
  g.origin = {-g.width() / 2, -g.depth() / 2};
  return g;
}

std::unique_ptr<hardware::simulated::Imager> makeGraphImager(const config::Scenario& s) {
  if (s.world.motion.moving())  // not silently static: the graph's probe has no world clock yet
    throw config::ConfigError("motion: a moving object runs in `sonoservo sim` only (not yet in the graph)");
  if (s.world.imaging ==
      config::ImagingMode::Contour) {  // no volume and no probe_image (the scenario parser rejects them)
    auto field = std::make_shared<imaging::PhantomField>(
        std::shared_ptr<const phantom::Phantom>(&s.world.phantom, [](const phantom::Phantom*) {}));
    // The scenario means exact contours: edges ramped so that segmentation recovers them to ~0.01 px.
    hardware::simulated::BinaryImagerOptions options;
    options.edge_px = imaging::EdgeRampOptions{}.edge_px;
    auto imager = std::make_unique<hardware::simulated::BinaryImager>(field, geometryFittingTheSections(s), options);
    if (!s.world.contact) return imager;
    // In contact only the coupled part of the image shows the object (as in `sonoservo sim`).
    return std::make_unique<hardware::simulated::CoupledImager>(std::move(imager), *s.world.contact,
                                                                options.background_level);
  }
  return hardware::simulated::makeWorldImager(s.world);
}

}  // namespace sonoservo::perception
