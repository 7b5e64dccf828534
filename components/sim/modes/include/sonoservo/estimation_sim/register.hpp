#pragma once
// Makes the model-free normal estimators available to the simulator as `normals:` values
// (straight_line, curved_line, quadric, kalman) with the scenario's estimator settings.

namespace sonoservo::estimation_sim {

void registerNormalSources();

}  // namespace sonoservo::estimation_sim
