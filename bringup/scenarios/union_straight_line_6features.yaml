description: >
  Thesis C.3, Figs C.15-C.16 (V2) on an analytic asymmetric object: model-free straight_line servoing with
  S6a = (xg, yg, alpha, sqrt_a, l1, phi2), gain 0.2, open loop (0, -1, 1.2) mm/s for 100 frames
  (start-up least squares for the first N_LS, then RLS), two successive targets; the pose must be
  recovered (thesis: 1.28e-3 cm and 0.38 deg).
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.012, 0.02, 0.03]}
    - {type: sphere, radius: 0.009, pose: [0.009, 0.008, 0.002, 0, 0, 0]}
    - {type: ellipsoid, semi_axes: [0.006, 0.004, 0.012], pose: [-0.01, -0.012, 0.0, 0.3, 0, 0]}
probe:
  start_pose: [0.002, 0.0, 0.001, 0.03, 0.02, -0.02]
targets:
  - pose: [0.001, 0.001, 0.0, 0.0, 0.05, -0.05]
  - pose: [-0.002, 0.003, -0.002, -0.08, 0.1, 0.0]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: straight_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}
contour_points: 400
control: {gain: 0.2, period: 0.04, max_iterations: 2500, tolerance: 1.0e-9}
imaging: contour
