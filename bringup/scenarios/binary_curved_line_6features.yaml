description: >
  Thesis 5.4, Figs 5.18-5.19 (V1) on rendered BINARY images (the thesis's 5.4 images: black section
  on white): the tilted asymmetric object of bringup/phantoms/asymmetric_union_tilted.yaml imaged at
  640 x 640 pixels of 0.1 mm, the contour extracted in every frame (OpenCV contour + sub-pixel
  refinement, 400 points at uniform arc length), s* segmented from the image taken at each target
  pose. Model-free curved line, S6a = (xg, yg, alpha, sqrt_a, l1, phi2), gain 0.2, open loop
  (0, -1, 1.2) mm/s for 100 frames, two successive targets: the pose must be recovered (thesis:
  1.28e-3 cm and 0.38 deg). The pixel grid leaves |s - s*| at about 1e-3 (phi2 up to 3e-2), hence
  the tolerance and run_to_horizon. The image lies below the transducer face (y in [0, 64] mm): the
  poses of the earlier centred image are moved back 32 mm along each pose's own Y axis, so the same
  planes are imaged (the features' y and the rotations' centre move with the origin).
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.0136, 0.0204, 0.0326], pose: [0, 0, 0, -0.266, -0.228, 0]}
    - {type: ellipsoid, semi_axes: [0.0046, 0.0056, 0.0112], pose: [0.0049, 0.0132, 0.0046, 0.215, -0.168, -0.568]}
probe:
  start_pose: [0.00102932, -0.0309412, -0.00271823, 0.107, 0.099, 0.069]
targets:
  - pose: [0.000976448, -0.0327431, -0.00208887, 0.073, 0.054, 0.067]
  - pose: [0.00230781, -0.0347209, 0.00171073, 0.035, 0.073, 0.061]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: curved_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 20}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}
contour_points: 400
control: {gain: 0.2, period: 0.04, max_iterations: 3500, tolerance: 5.0e-2, run_to_horizon: true}
imaging: binary
capture: image
probe_image: {width: 0.064, depth: 0.064, pixels: [640, 640]}
