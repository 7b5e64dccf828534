description: >
  B1 on rendered B-mode images: the ellipsoid scenario of thesis 5.2.1 (S5a, gain 0.7, model
  normals) with a simulated linear probe (80 x 80 mm, 640 x 640 px, speckle fixed in the tissue)
  and the polar snake in the loop; the error ends on the segmentation noise floor.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.006, -0.004, 0.012, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.002, 0.003, 0.004, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, l1]
normals: model
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 500, tolerance: 1.0e-3, run_to_horizon: true}
noise: {contour_std: 0.0, seed: 0}
imaging: bmode
probe_image: {width: 0.08, depth: 0.08, pixels: [640, 640], seed: 3}
