description: >
  Thesis 5.2.2, Figs 5.10-5.11 (F2): model-free curved-line servoing on the ellipsoid with 0.4 mm
  contour noise (beta 0.95, f0 1e2 as in the thesis), S5a, gain 0.7, 600 frames. The in-image
  tangent comes from a Fourier low-pass of r(theta) (METHOD 12.2); the error ends on a noise floor.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, l1]
normals: curved_line
estimator: {beta: 0.95, f0: 1.0e2, epsilon0: 1.0e-10, n_ls: 20, tangent: fourier}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 20}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 1.0e-2, run_to_horizon: true}
noise: {contour_std: 4.0e-4, seed: 2}
imaging: contour
