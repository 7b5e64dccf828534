#pragma once
// Makes `imaging: bmode` available to the simulator: a simulated B-mode probe renders the image at
// the probe pose and a polar snake tracks the section in it (issue #5 item 4).
namespace sonoservo::imaging_sim {

void registerImagingModes();

}  // namespace sonoservo::imaging_sim
