description: >
  X4 in simulation (thesis 5.5.4, Fig. 5.26): six features S6b (xg, yg, alpha, sqrt_a, phi1, phi2)
  on a roughly asymmetric object, the thesis's model-free curved line (beta 0.8, f0 1e6, eps0 1e-10,
  N_LS 60), lambda 0.05, 70 open-loop frames moving away from the target, in contact at 2 N with vy
  under force control. The object is a pear: an ellipsoidal body with a smaller tilted lobe 10 mm
  off its centre (the thesis's gelatin object is not described beyond "roughly asymmetric"). Images
  are binary (0.1 mm pixels): on simulated B-mode images the curved line does not estimate the
  normals of this object (docs/results.md, X4). update_min_motion (a project option, off by default)
  skips the estimator update until the probe has moved 0.1 mm since the last one: without it the
  normals drift to 30-80 degrees once the probe slows down near the target and the pose is not
  recovered. The thesis ran about 120 s: 3000 frames here.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.012, 0.008, 0.02], pose: [0, 0.028, 0, 0.2, 0.3, 0]}
    - {type: ellipsoid, semi_axes: [0.007, 0.006, 0.012], pose: [0.01, 0.031, 0.002, -0.2, 0.25, 0.5]}
  combine: union
probe:
  start_pose: [0.003, -0.002, -0.003, 0.05, -0.06, 0.04]
targets:
  - pose: [0, 0.002, 0, 0, 0, 0]
features: [xg, yg, alpha, sqrt_a, phi1, phi2]
normals: curved_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 60, update_min_motion: 1.0e-4}
excitation: {velocity: [0.001, 0, -0.001, 0.01, 0.01, 0.0], iterations: 70}
contour_points: 400
# |s - s*| mixes m, rad and the dimensionless phi2 (about 12.8 here), whose pixel noise (0.03 RMS
# at the target, 0.1 mm pixels) sets the floor: the pose is the figure that matters.
control: {gain: 0.05, period: 0.04, max_iterations: 3000, tolerance: 0.1, run_to_horizon: true}
imaging: binary
capture: image
probe_image: {width: 0.064, depth: 0.064, pixels: [640, 640]}
contact:
  plane: {point: [0, 0, 0], normal: [0, -1, 0]}
  stiffness: 1000
  damping: 10
force_sensor: {rate: 1000, force_noise: 0.05, torque_noise: 0.002, seed: 3}
force: {axis: y, desired: 2.0, gain: 0.01, max: 6.0}
