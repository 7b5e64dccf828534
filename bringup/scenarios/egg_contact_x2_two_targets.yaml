description: >
  X2 in simulation (thesis 5.5.2, Fig. 5.24): the probe in contact at 2 N with vy under force
  control, four features S4 (xg, yg, alpha, sqrt_a; the thesis dropped l1, coupled with sqrt_a),
  model-free straight line (beta 0.95, f0 1e8, the thesis's; eps0 1e-10, N_LS 10), two successive
  targets. The thesis's ultrasound phantom is the egg-shaped hypoechoic object of U2 (a B-mode
  intensity volume, resliced at the probe pose, tracked by the polar snake) under a skin 2 mm above
  both targets' probe origins; elastic tissue 1000 N/m (2 N: 2 mm deep). The probe starts 2 mm above
  the skin (its first image is silent) and approaches until it presses 2 N; where the tilted face
  leaves the skin the image is black (acoustic coupling).
volume:
  generate: {shape: egg, spacing: 2.0e-4, seed: 1}
  kind: intensity
probe:
  start_pose: [0.003, -0.004, 0.004, 0.1, -0.12, 0.05]
targets:
  - {pose: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], hold: 100}
  - pose: [-0.002, 0.0, -0.003, -0.08, 0.1, -0.05]
features: [xg, yg, alpha, sqrt_a]
normals: straight_line
estimator: {beta: 0.95, f0: 1.0e8, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 10}
contour_points: 400
# As U2: |s - s*| mixes m and rad, its floor (about 1e-2) is alpha's segmentation noise.
control: {gain: 0.7, period: 0.04, max_iterations: 940, tolerance: 2.0e-2, run_to_horizon: true}
imaging: bmode
capture: image
probe_image: {width: 0.05, depth: 0.04, pixels: [500, 400], origin: [-0.025, 0.005], seed_point: [0.0, 0.025]}
contact:
  plane: {point: [0, -0.002, 0], normal: [0, -1, 0]}
  stiffness: 1000
  damping: 10
force_sensor: {force_noise: 0.05, torque_noise: 0.002, seed: 2}
force: {axis: y, desired: 2.0, gain: 0.01, max: 6.0}
