#pragma once
// The simulated imager behind the `imaging` component's probe for a scenario, DDS-free, so that
// other code (the mission capturing s* at a target pose) forms the same images as the graph:
//   imaging: contour | binary -> binary imager (black section on white); bmode -> B-mode imager;
//   a `volume:` -> volume reslicing (hardware::simulated::makeWorldImager).
// An `imaging: contour` scenario describes no image: 640 x 480 pixels centred on the probe origin
// with the square pixel (a multiple of 0.01 mm, at least 0.1 mm) that keeps the sections at the
// start and target poses inside the central 75 % of the image (a section cut by the border would
// change the moments); 0.16 mm for the ellipsoid scenarios.
#include <memory>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"

namespace sonoservo::config {
struct Scenario;
}

namespace sonoservo::perception {

/// The imager keeps a pointer to scenario.world.phantom: the scenario must outlive it. Throws
/// config::ConfigError for a bad probe_image / volume.
std::unique_ptr<hardware::simulated::Imager> makeGraphImager(const config::Scenario& scenario);

/// The geometry chosen for an `imaging: contour` scenario (see above).
ImageGeometry geometryFittingTheSections(const config::Scenario& scenario);

}  // namespace sonoservo::perception
