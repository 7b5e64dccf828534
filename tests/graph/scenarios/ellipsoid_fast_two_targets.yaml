description: >
  End-to-end test scenario with two targets and a hold: gain 2.0, tolerance 1e-3, 10 still frames
  after the first target.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - {pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2], hold: 10}
  - pose: [0.003, -0.001, -0.003, 0.1, -0.15, 0.3]
features: [xg, yg, alpha, sqrt_a, l1]
normals: model
contour_points: 400
control: {gain: 2.0, period: 0.04, max_iterations: 400, tolerance: 1.0e-3}
imaging: contour
