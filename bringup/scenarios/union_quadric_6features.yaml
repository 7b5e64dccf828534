description: >
  Thesis C.3 (V3): the quadric estimator in V1's conditions (union_curved_line_6features.yaml:
  S6a with phi2, gain 0.2, open loop (0, -1, 1.2) mm/s for 100 frames, two targets). The thesis gives
  no tuning and reports that the run "completely diverged"; here the C10 tuning (beta 1.0, f0 1e2,
  epsilon0 1e-20, N_LS = N = 21).
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.0136, 0.0204, 0.0326], pose: [0, 0, 0, -0.266, -0.228, 0]}
    - {type: ellipsoid, semi_axes: [0.0046, 0.0056, 0.0112], pose: [0.0049, 0.0132, 0.0046, 0.215, -0.168, -0.568]}
probe:
  start_pose: [-0.001, 0.0008, 0.0008, 0.107, 0.099, 0.069]
targets:
  - pose: [-0.0011, -0.0009, 0.0003, 0.073, 0.054, 0.067]
  - pose: [0.0004, -0.0028, 0.0029, 0.035, 0.073, 0.061]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: quadric
estimator: {beta: 1.0, f0: 1.0e2, epsilon0: 1.0e-20, n_ls: 21, segment_points: 21}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}
contour_points: 400
control: {gain: 0.2, period: 0.04, max_iterations: 3500, tolerance: 1.0e-9}
imaging: contour
