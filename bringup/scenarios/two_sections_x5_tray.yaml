description: >
  X5 in simulation (thesis 5.5.5, Fig. 5.27): a phantom with two sections in the same image (two
  ellipsoids side by side, 24 mm apart, each section nearly elliptic) on a tray moved by hand
  (waypoints from 20 s to 44 s: up to 4 mm and 0.03 rad), B-mode images with one polar snake per
  section, 2 x S5a = 10 features stacked (METHOD 10.3), model-free straight line (beta 0.95, f0 1e8,
  the X2 tuning; the thesis: "line-based", kind not given), gain 0.7, in contact at 2 N with vy
  under force control (skin 2 mm above the target's probe origin, 1000 N/m), the plain law without
  motion prediction as the thesis (compensation: none), 400 points per section (the thesis: 50).
  The probe follows the moving phantom with lag; the error norm mixes m and rad (alpha's
  segmentation noise sets its floor, as U1/U2).
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.008, 0.006, 0.02], pose: [-0.012, 0.03, 0, 0.2, 0.1, 0]}
    - {type: ellipsoid, semi_axes: [0.006, 0.005, 0.015], pose: [0.012, 0.035, 0.002, -0.1, 0.3, 0.2]}
probe:
  start_pose: [0.002, 0.0, 0.002, 0.03, -0.04, 0.02]
targets:
  - pose: [0, 0, 0, 0, 0, 0]
sections: 2
features: [xg, yg, alpha, sqrt_a, l1]
normals: straight_line
estimator: {beta: 0.95, f0: 1.0e8, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [0.001, 0, -0.002, 0.01, 0.01, 0], iterations: 20}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 1500, tolerance: 2.0e-2, run_to_horizon: true}
imaging: bmode
probe_image: {width: 0.064, depth: 0.064, pixels: [640, 640], seed: 6}
contact:
  plane: {point: [0, -0.002, 0], normal: [0, -1, 0]}
  stiffness: 1000
  damping: 10
force_sensor: {force_noise: 0.05, torque_noise: 0.002, seed: 2}
force: {axis: y, desired: 2.0, gain: 0.01, max: 6.0}
motion:
  type: waypoints
  times: [20, 26, 32, 38, 44]
  poses: [[0, 0, 0, 0, 0, 0], [0.004, 0, -0.003, 0, 0.02, 0], [0.002, 0, 0.004, 0.02, 0, -0.03], [-0.003, 0, 0.001, 0, -0.02, 0.02], [0, 0, 0, 0, 0, 0]]
compensation: none
