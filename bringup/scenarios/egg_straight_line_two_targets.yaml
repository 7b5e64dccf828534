description: >
  Thesis 5.3, Figs C.11-C.12 (U2): the egg-shaped hypoechoic object inside a speckled phantom, as a
  B-mode intensity volume (generated in memory by the `sonoservo_volume egg` generator; no file is
  needed), resliced at the probe pose (0.1 mm pixels) and tracked by the polar snake. Five features
  S5a, model-free straight line (beta 0.8, f0 1e4, eps0 1e-10, N_LS 10), open loop (-4, 0, -3) mm/s
  for N_LS frames, gain 0.7; target 1, a 100-frame pause (no excitation), then target 2. The
  desired features are segmented from the images acquired at the targets (capture: image).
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
normals: straight_line
estimator: {beta: 0.8, f0: 1.0e4, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [-0.004, 0, -0.003, 0, 0, 0], iterations: 10}
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 940, tolerance: 2.0e-2, run_to_horizon: true}
imaging: bmode
capture: image
probe_image: {width: 0.05, depth: 0.04, pixels: [500, 400], origin: [-0.025, 0.005], seed_point: [0.0, 0.025]}
# 10 + 940 + 100 + 940 = 1990 frames (the thesis's horizon is 2000). |s - s*| mixes m and rad: its
# floor (about 1e-2) is alpha's segmentation noise; the centroid settles to a few 1e-5 m (docs/results.md).
