// Registers `imaging: bmode` and `imaging: binary` with the simulator (issue #5 item 4).
#include "image_sensor.hpp"
#include "sonoservo/hardware/simulated/world_imager.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::imaging_sim {

namespace {

// The world time the loop sets (SectionSensor::setWorldTime) is the moving object's clock.
std::unique_ptr<sim::SectionSensor> makeImageSensor(const config::Scenario& s) {
  auto clock = std::make_shared<double>(0.0);
  auto imager = hardware::simulated::makeWorldImager(s.world, [clock] { return *clock; });
  return std::make_unique<ImageSensor>(s, std::move(imager), clock);
}

}  // namespace

void registerImagingModes() {
  sim::registerImagingMode(config::ImagingMode::BMode, makeImageSensor);
  sim::registerImagingMode(config::ImagingMode::Binary, makeImageSensor);
}

}  // namespace sonoservo::imaging_sim
