description: >
  Regression of the six-feature model-free servo (issue #3) on the tilted asymmetric union of V1/V2
  (bringup/phantoms/asymmetric_union_tilted.yaml) from other poses: straight-line normals, the
  thesis's open loop (0, -1, 1.2) mm/s x 100 frames, one target; the pose must be recovered within
  1e-5 m and 2e-3 rad.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.0136, 0.0204, 0.0326], pose: [0, 0, 0, -0.266, -0.228, 0]}
    - {type: ellipsoid, semi_axes: [0.0046, 0.0056, 0.0112], pose: [0.0049, 0.0132, 0.0046, 0.215, -0.168, -0.568]}
probe:
  start_pose: [0.0, -0.0015, 0.001, 0.05, 0.08, 0.03]
targets:
  - pose: [0.001, 0.0005, -0.0005, 0.09, 0.04, 0.08]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: straight_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 10}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}
contour_points: 400
control: {gain: 0.5, period: 0.04, max_iterations: 1500, tolerance: 1.0e-10}
imaging: contour
