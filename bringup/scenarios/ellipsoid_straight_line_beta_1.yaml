description: >
  Thesis C.1, Fig. C.5a,b (C4): the straight line with beta 1.0. S5a, gain 0.7, period 40 ms, open loop (-4, 0, -3) mm/s for the 10 start-up frames.
  As C1 (ellipsoid_straight_line.yaml) except the parameter named.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, l1]
normals: straight_line
estimator: {beta: 1.0, f0: 1.0e8, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 10}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 1000, tolerance: 1.0e-6}
imaging: contour
