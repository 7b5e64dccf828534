description: >
  Through the graph with a hand-eye error of 5 mm and 3 degrees (the contact issue's acceptance;
  tolerance 1e-4, 3.5 decades below the start: to 1e-6 the graph took 508, 957, and in two runs more
  than 800 and 1500 frames, the simulated loop 594; the tail below 1e-5 depends on the frame timing):
  Thesis 5.2.2, Figs 5.8-5.9 (F1): model-free servoing on the ellipsoid (1, 2.5, 4) cm with the
  curved-line estimator (beta 0.9, f0 5e3, epsilon0 1e-10, N_LS 20), S5a features, gain 0.7,
  period 40 ms, no noise. Open loop (-4, 0, -3) mm/s for the 20 start-up frames (METHOD 13.7).
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, l1]
normals: curved_line
estimator: {beta: 0.9, f0: 5.0e3, epsilon0: 1.0e-10, n_ls: 20}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 20}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 1500, tolerance: 1.0e-4}
imaging: contour
hand_eye: {flange_T_probe: [0, 0, 0.12, 0, 0, 0], error: [0.0028868, 0.0028868, 0.0028868, 0.030230, 0.030230, 0.030230]}
