description: >
  Thesis C.3, Fig. C.19 (V5): the straight line (beta 0.8, f0 1e6, epsilon0 1e-10, N_LS 10) in V4's
  conditions (union_quadric_small_offset.yaml: 0.7 mm and 0.017 rad from target 1, the same open
  loop for 41 frames), 1500 servo frames. The thesis: smooth, performs well.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.0136, 0.0204, 0.0326], pose: [0, 0, 0, -0.266, -0.228, 0]}
    - {type: ellipsoid, semi_axes: [0.0046, 0.0056, 0.0112], pose: [0.0049, 0.0132, 0.0046, 0.215, -0.168, -0.568]}
probe:
  start_pose: [-0.0006, -0.0013, 0.0007, 0.083, 0.044, 0.077]
targets:
  - pose: [-0.0011, -0.0009, 0.0003, 0.073, 0.054, 0.067]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: straight_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 41}
contour_points: 400
control: {gain: 0.2, period: 0.04, max_iterations: 1500, tolerance: 1.0e-5}
imaging: contour
