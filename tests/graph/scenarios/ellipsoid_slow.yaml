description: >
  Fault-injection test scenario: the default scenario (B1, ellipsoid_model_l1) with a gain of 0.7
  and a tolerance of 1e-4, so the probe moves for about 10 s of real time: long enough to stall,
  kill or restart a stage while it moves.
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
control: {gain: 0.7, period: 0.04, max_iterations: 800, tolerance: 1.0e-4}
imaging: contour
