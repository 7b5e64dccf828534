description: >
  X1 in simulation (thesis 5.5.1, Fig. 5.22): a ball of 40 mm diameter (a ping-pong ball; no
  knowledge of its size or position is used), imaged as B-mode images and tracked by the polar
  snake, three features S3 = (xg, yg, sqrt_a), model-free curved line (the figure caption's; the
  text says straight line) with beta 0.8, f0 1e6, epsilon0 1e-10, N_LS 60, gain 0.1. The target is
  learned first (s* segmented from the image at the target pose); the probe then moves away from it
  at constant velocity (2, 1, 1.5) mm/s for the 60 start-up frames and servoes back, 2000 frames
  (80 s, as the thesis's run). Three features fix three DOF: the ball's image, not the probe's
  rotation, is the target. The thesis's water tank is rendered as speckled tissue (the renderer has
  no water), the ball as a hypoechoic disc. update_min_motion 1e-4 m (a project option, as X4):
  updated every frame, the creeping probe's estimator fits the snake's jitter and sqrt(a) stays
  0.2 mm off (tests/sim_modes/test_estimator_sweeps.cpp).
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.02, 0.02, 0.02], pose: [0, 0.032, 0, 0, 0, 0]}
probe:
  start_pose: [0.003, 0.0, 0.008, 0, 0, 0]
targets:
  - pose: [0.003, 0.0, 0.008, 0, 0, 0]
features: [xg, yg, sqrt_a]
normals: curved_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 60, update_min_motion: 1.0e-4}
excitation: {velocity: [0.002, 0.001, 0.0015, 0, 0, 0], iterations: 60}
contour_points: 400
control: {gain: 0.1, period: 0.04, max_iterations: 2000, tolerance: 2.0e-4, run_to_horizon: true}
imaging: bmode
capture: image
probe_image: {width: 0.064, depth: 0.064, pixels: [640, 640], seed: 4, seed_point: [0.0, 0.032]}
