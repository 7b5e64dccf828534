description: >
  Thesis C.1, Figs C.9-C.10 (C11): the quadric (beta 1.0, f0 1e2, epsilon0 1e-20, N_LS 21, N 21)
  with 0.4 mm contour noise (seed fixed), S5 with phi1, 400 frames to the horizon: the thesis
  reports a shaky velocity and path, "not robust". Open loop (-4, 0, -3) mm/s for 21 frames.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, phi1]
normals: quadric
estimator: {beta: 1.0, f0: 1.0e2, epsilon0: 1.0e-20, n_ls: 21, segment_points: 21, tangent: fourier}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 21}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 400, tolerance: 1.0e-2, run_to_horizon: true}
noise: {contour_std: 4.0e-4, seed: 2}
imaging: contour
