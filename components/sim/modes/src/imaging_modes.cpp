// Registers `imaging: bmode` and `imaging: binary` with the simulator (issue #5 item 4).
#include "bmode_sensor.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::imaging_sim {

void registerImagingModes() {
  sim::registerImagingMode("bmode", [](const sim::Scenario& s) -> std::unique_ptr<sim::SectionSensor> {
    if (s.sections != 1) throw sim::ConfigError("imaging: bmode tracks one section (sections: 1)");
    const ImagingSettings settings = imagingSettingsFromYaml(s);
    auto probe = makeScenarioImager(s, settings, volumeSourceFromYaml(s));
    return std::make_unique<SnakeSensor>(s, settings, std::move(probe));
  });
  sim::registerImagingMode("binary", [](const sim::Scenario& s) -> std::unique_ptr<sim::SectionSensor> {
    const ImagingSettings settings = imagingSettingsFromYaml(s);
    auto probe = makeScenarioImager(s, settings, volumeSourceFromYaml(s));
    return std::make_unique<BinarySensor>(s, settings, std::move(probe));
  });
}

}  // namespace sonoservo::imaging_sim
