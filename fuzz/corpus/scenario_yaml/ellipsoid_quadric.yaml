description: >
  Thesis C.1, Figs C.7-C.8 (C10): model-free quadric-surface servoing on the ellipsoid
  (beta 1, f0 1e2, epsilon0 1e-20, N_LS 21, 21-point segments), features with phi1 fifth as in
  the figure legends, gain 0.7, no noise.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, phi1]
normals: quadric
estimator: {beta: 1.0, f0: 1.0e2, epsilon0: 1.0e-20, n_ls: 21, segment_points: 21}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 21}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 1000, tolerance: 1.0e-5}
imaging: contour
