description: >
  Thesis 5.2.1, Fig. 5.4 (B1): model-based servoing on the ellipsoid (1, 2.5, 4) cm, features (xg, yg, alpha, sqrt_a, l1), gain 0.7, period 40 ms, 400 points, no noise.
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
control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 1.0e-6}
noise: {contour_std: 0.0, seed: 0}
imaging: contour
