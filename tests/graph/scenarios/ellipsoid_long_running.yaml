description: >
  Topic-tools test scenario: the default scenario (B1, ellipsoid_model_l1) with a gain of 0.07
  instead of 0.7, so the graph servoes for minutes of real time and is still running, whatever
  the machine's load, while the test lists, measures and echoes its topics (the default one ends
  after ~19 s, which a loaded machine's checks can outlast). The test interrupts it.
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
control: {gain: 0.07, period: 0.04, max_iterations: 6000, tolerance: 1.0e-6}
imaging: contour
