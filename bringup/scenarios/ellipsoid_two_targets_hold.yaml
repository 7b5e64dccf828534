description: >
  Two-target sequence (thesis 5.3 task on the mathematical ellipsoid): curved-line model-free
  servoing reaches target 1, stays still for 250 frames (10 s, no excitation: the stabilised RLS
  must keep its covariance bounded), then reaches target 2.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - {pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2], hold: 250}
  - pose: [0.003, -0.001, -0.003, 0.1, -0.15, 0.3]
features: [xg, yg, alpha, sqrt_a, l1]
normals: curved_line
estimator: {beta: 0.9, f0: 5.0e3, epsilon0: 1.0e-10, n_ls: 20}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 20}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 1200, tolerance: 1.0e-6}
imaging: contour
