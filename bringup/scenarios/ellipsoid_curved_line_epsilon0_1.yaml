description: >
  Thesis 5.2.2, Fig. 5.13a,b (F6): the curved line with epsilon0 1.0 (beta 0.9, f0 5e3,
  N_LS 20): the thesis reports convergence with large velocity transients. S5a, gain 0.7, period 40 ms, no noise, open loop (-4, 0, -3) mm/s for the 20 start-up frames.
  As F1 (ellipsoid_curved_line.yaml) except the parameter named.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, l1]
normals: curved_line
estimator: {beta: 0.9, f0: 5.0e3, epsilon0: 1.0, n_ls: 20}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 20}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 800, tolerance: 1.0e-6}
imaging: contour
