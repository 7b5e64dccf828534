#pragma once
// Makes `imaging: bmode` and `imaging: binary` available to the simulator: a simulated probe forms
// the image at the probe pose (from the phantom or a volume), a segmentation finds the section.
// bmode: a simulated B-mode probe renders the image at
// the probe pose and a polar snake tracks the section in it (issue #5 item 4).
namespace sonoservo::imaging_sim {

void registerImagingModes();

}  // namespace sonoservo::imaging_sim
