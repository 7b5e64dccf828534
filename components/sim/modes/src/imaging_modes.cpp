// Registers `imaging: bmode` and `imaging: binary` with the simulator (issue #5 item 4).
#include "image_sensor.hpp"
#include "sonoservo/hardware/simulated/world_imager.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::imaging_sim {

void registerImagingModes() {
  sim::registerImagingMode(config::ImagingMode::BMode,
                           [](const config::Scenario& s) -> std::unique_ptr<sim::SectionSensor> {
                             return std::make_unique<ImageSensor>(s, hardware::simulated::makeWorldImager(s.world));
                           });
  sim::registerImagingMode(config::ImagingMode::Binary,
                           [](const config::Scenario& s) -> std::unique_ptr<sim::SectionSensor> {
                             return std::make_unique<ImageSensor>(s, hardware::simulated::makeWorldImager(s.world));
                           });
}

}  // namespace sonoservo::imaging_sim
