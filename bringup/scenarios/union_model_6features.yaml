description: >
  Six-feature model-based servoing on an asymmetric union (ellipsoid + sphere + lobe), features
  S6a = (xg, yg, alpha, sqrt_a, l1, phi2) with the 6x6 inverse, two successive targets; the
  probe must recover both target poses, not only the images.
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
normals: model
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 1500, tolerance: 1.0e-9}
imaging: contour
