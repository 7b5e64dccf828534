description: >
  Thesis C.3, Figs C.17-C.18 (V4): the quadric (beta 0.7, f0 1e2, epsilon0 1e-20, N_LS = N = 41)
  from a small displacement of target 1 of V1 (0.7 mm and 0.017 rad), on the tilted asymmetric union,
  S6a with phi2, gain 0.2, open loop (0, -1, 1.2) mm/s for the 41 start-up frames, 1000 servo frames.
  The thesis: converges, but the velocity is too shaky although the images are perfect.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.0136, 0.0204, 0.0326], pose: [0, 0, 0, -0.266, -0.228, 0]}
    - {type: ellipsoid, semi_axes: [0.0046, 0.0056, 0.0112], pose: [0.0049, 0.0132, 0.0046, 0.215, -0.168, -0.568]}
probe:
  start_pose: [-0.0006, -0.0013, 0.0007, 0.083, 0.044, 0.077]
targets:
  - pose: [-0.0011, -0.0009, 0.0003, 0.073, 0.054, 0.067]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: quadric
estimator: {beta: 0.7, f0: 1.0e2, epsilon0: 1.0e-20, n_ls: 41, segment_points: 41}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 41}
contour_points: 400
control: {gain: 0.2, period: 0.04, max_iterations: 1000, tolerance: 1.0e-5}
imaging: contour
