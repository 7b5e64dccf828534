description: >
  Thesis 5.2.2, Fig. 5.12e,f (F5): the curved line with beta 0.035 (0.04 in the thesis's text):
  the thesis reports a degraded response (velocities up to 1.5 m/s). Horizon 400 frames.
  S5a, gain 0.7, period 40 ms, no noise, open loop (-4, 0, -3) mm/s for the 20 start-up frames.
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
estimator: {beta: 0.035, f0: 5.0e3, epsilon0: 1.0e-10, n_ls: 20}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 20}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 400, tolerance: 1.0e-6}
imaging: contour
