#include "sonoservo/perception/graph_probe.hpp"

#include <cmath>

#include "imaging_settings.hpp"  // components/sim/modes: the simulator's probe from a scenario
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/imaging/anti_aliased_section.hpp"
#include "sonoservo/imaging/phantom_field.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/sim/scenario.hpp"

namespace sonoservo::perception {

ImageGeometry geometryFittingTheSections(const sim::Scenario& s) {
  double half_x = 0, half_y = 0;
  std::vector<Pose> poses{s.start_pose};
  for (const auto& t : s.targets) poses.push_back(t.pose);
  for (const Pose& pose : poses) {
    try {
      for (const Contour& c : phantom::slice(s.phantom, pose))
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

std::unique_ptr<hardware::simulated::Imager> makeGraphImager(const sim::Scenario& s) {
  if (s.imaging == "contour") {  // no volume and no probe_image (the scenario parser rejects them)
    auto field = std::make_shared<imaging::PhantomField>(
        std::shared_ptr<const phantom::Phantom>(&s.phantom, [](const phantom::Phantom*) {}));
    // The scenario means exact contours: edges ramped so that segmentation recovers them to ~0.01 px.
    hardware::simulated::BinaryImagerOptions options;
    options.edge_px = imaging::EdgeRampOptions{}.edge_px;
    return std::make_unique<hardware::simulated::BinaryImager>(field, geometryFittingTheSections(s), options);
  }
  const imaging_sim::ImagingSettings settings = imaging_sim::imagingSettingsFromYaml(s);
  return imaging_sim::makeScenarioImager(s, settings, imaging_sim::volumeSourceFromYaml(s));
}

}  // namespace sonoservo::perception
