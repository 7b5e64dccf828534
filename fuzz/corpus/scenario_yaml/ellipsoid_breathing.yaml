description: >
  A breathing-like motion (issue #13): B1's ellipsoid (1, 2.5, 4) cm moves 10 mm along the world Z
  axis, out of the image plane, and 3 mm along X, with a 4 s period; model normals, S5a (xg, yg,
  alpha, sqrt_a, l1), gain 0.7. The probe converges, then tracks for 20 s with the periodic
  predictor fed forward (compensation: periodic, the breathing period known). Run with
  `compensation: none` the error lags the motion.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, l1]
normals: model
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 750, tolerance: 1.0e-3, run_to_horizon: true}
motion: {type: periodic, amplitude: [0.003, 0, 0.01, 0, 0, 0], period: 4.0}
compensation: {type: periodic, period: 4.0}
