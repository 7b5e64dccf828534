description: >
  B1 on rendered B-mode images: the ellipsoid scenario of thesis 5.2.1 (S5a, gain 0.7, model
  normals) with a simulated linear probe (80 x 80 mm, 640 x 640 px, speckle fixed in the tissue)
  and the polar snake in the loop; the error ends on the segmentation noise floor. The image lies
  below the transducer face (y in [0, 80] mm): the thesis's poses, which put the probe origin at
  the image centre, are moved back 40 mm along each pose's own Y axis, so the same planes are imaged.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
probe:
  start_pose: [0.0212915, -0.0404179, 0.00568302, 0.25, -0.45, 0.35]
targets:
  - pose: [-0.00926914, -0.0357606, 0.0106912, -0.15, 0.2, -0.2]
features: [xg, yg, alpha, sqrt_a, l1]
normals: model
contour_points: 400
# |s - s*| mixes m and rad: its floor (about 1.2e-3) is alpha's segmentation noise.
control: {gain: 0.7, period: 0.04, max_iterations: 500, tolerance: 2.0e-3, run_to_horizon: true}
noise: {contour_std: 0.0, seed: 0}
imaging: bmode
probe_image: {width: 0.08, depth: 0.08, pixels: [640, 640], seed: 3}
