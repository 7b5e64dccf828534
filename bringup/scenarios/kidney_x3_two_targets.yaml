description: >
  X3 in simulation (thesis 5.5.3, Fig. 5.25): a motionless lamb kidney (a bean of two overlapping
  ellipsoids, 60 x 34 x 26 mm), imaged as B-mode images and tracked by the polar snake, five
  features S5a (xg, yg, alpha, sqrt_a, l1; the thesis: no sixth, the section being nearly
  symmetric), model-free straight line with the thesis's beta 0.8 and f0 1e5 (epsilon0 1e-10 and
  N_LS 10 chosen, not given), gain 0.3 (not given), open loop (-4, 0, -3) mm/s for 10 frames, two
  successive targets, 1250 frames each (the thesis's run took about 200 s for both). The renderer
  has no water: the tissue around the kidney is speckled.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.013, 0.028, 0.017], pose: [0, 0.032, 0, 0, 0, 0.12]}
    - {type: ellipsoid, semi_axes: [0.011, 0.014, 0.012], pose: [0.004, 0.044, 0.002, 0, 0, -0.4]}
probe:
  start_pose: [0.003, -0.004, 0.005, 0.12, -0.1, 0.08]
targets:
  - {pose: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], hold: 100}
  - pose: [-0.002, 0.001, -0.004, -0.08, 0.1, -0.05]
features: [xg, yg, alpha, sqrt_a, l1]
normals: straight_line
estimator: {beta: 0.8, f0: 1.0e5, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 10}
contour_points: 400
# |s - s*| mixes m and rad: its floor is alpha's segmentation noise (as U1, U2).
control: {gain: 0.3, period: 0.04, max_iterations: 1250, tolerance: 2.0e-2, run_to_horizon: true}
imaging: bmode
capture: image
probe_image: {width: 0.08, depth: 0.07, pixels: [800, 700], seed: 5, seed_point: [0.0, 0.034]}
