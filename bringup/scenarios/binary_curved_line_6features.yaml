description: >
  Thesis 5.4, Figs 5.18-5.19 (V1) on rendered binary images: the asymmetric object (the union of
  bringup/phantoms/asymmetric_union.yaml) imaged as a black section on white (64 x 64 mm, 0.1 mm
  pixels), the contour extracted in every frame (OpenCV contour + sub-pixel refinement, 400 points
  at uniform polar angles). Model-free curved line, S6a = (xg, yg, alpha, sqrt_a, l1, phi2), gain
  0.2, open loop (0, -1, 1.2) mm/s for 100 frames (start-up least squares for the first N_LS, then
  RLS), two successive targets whose desired images are captured at known poses: the pose must be
  recovered (thesis: 1.28e-3 cm and 0.38 deg).
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.012, 0.02, 0.03]}
    - {type: sphere, radius: 0.009, pose: [0.009, 0.008, 0.002, 0, 0, 0]}
    - {type: ellipsoid, semi_axes: [0.006, 0.004, 0.012], pose: [-0.01, -0.012, 0.0, 0.3, 0, 0]}
probe:
  start_pose: [0.002, 0.0, 0.001, 0.03, 0.02, -0.02]
targets:
  - pose: [0.001, 0.001, 0.0, 0.0, 0.05, -0.05]
  - pose: [-0.002, 0.003, -0.002, -0.08, 0.1, 0.0]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: curved_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 20}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}
contour_points: 400
control: {gain: 0.2, period: 0.04, max_iterations: 1000, tolerance: 1.0e-5, run_to_horizon: true}
imaging: binary
capture: image
probe_image: {width: 0.064, depth: 0.064, pixels: [640, 640]}
