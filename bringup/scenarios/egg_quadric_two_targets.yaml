description: >
  Thesis C.2, Figs C.13-C.14 (U3): the quadric estimator (beta 1.0, f0 1e5, epsilon0 1e-20,
  N_LS = N = 17) in U1/U2's conditions (egg_straight_line_two_targets.yaml: the B-mode egg volume,
  the polar snake, S5a, gain 0.7, open loop (-4, 0, -3) mm/s for the 17 start-up frames, target 1,
  100 still frames, target 2). The thesis: unsatisfactory, the features do not converge smoothly,
  the velocity is very shaky, highly sensitive to tuning.
# The volume is generated in memory at each run (about 1 s). To image a file instead, write it with
# `build/bin/sonoservo_volume egg out/egg.mha` and use {file: ../../out/egg.mha, kind: intensity}
# (relative to this folder); with both file and generate, the file is written on first use.
volume:
  generate: {shape: egg, spacing: 2.0e-4, seed: 1}
  kind: intensity
probe:
  start_pose: [0.003, -0.002, 0.004, 0.1, -0.12, 0.15]
targets:
  - {pose: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], hold: 100}
  - pose: [-0.002, 0.001, -0.003, -0.08, 0.1, -0.1]
features: [xg, yg, alpha, sqrt_a, l1]
normals: quadric
estimator: {beta: 1.0, f0: 1.0e5, epsilon0: 1.0e-20, n_ls: 17, segment_points: 17}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 17}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 940, tolerance: 2.0e-2, run_to_horizon: true}
imaging: bmode
capture: image
probe_image: {width: 0.05, depth: 0.04, pixels: [500, 400], origin: [-0.025, 0.005], seed_point: [0.0, 0.025]}
# 17 + 940 + 100 + 940 = 1997 frames (the thesis's horizon is 2000). |s - s*| mixes m and rad: its
# floor (about 1e-2) is alpha's segmentation noise; the centroid settles to a few 1e-5 m (docs/results.md).
