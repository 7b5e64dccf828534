description: >
  Regression of the six-feature model-free servo (issue #3) on a second asymmetric union (one of
  the random objects of tests/sim_modes/model_free_union_batch.cpp): a tilted ellipsoid body with
  a tilted ellipsoidal lobe and a spherical bulge, both off the image plane; curved-line normals,
  the thesis's open loop (0, -1, 1.2) mm/s x 100 frames, one target a few mm and degrees from the
  start; the pose must be recovered within 1e-5 m and 2e-3 rad.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.0126098, 0.0213744, 0.0262933], pose: [0, 0, 0, 0.328747, -0.223256, 0]}
    - {type: ellipsoid, semi_axes: [0.00772663, 0.00423697, 0.0120055], pose: [0.00632068, -0.0164201, -0.00363332, 0.132881, 0.24177, 0.638231]}
    - {type: sphere, radius: 0.0067636, pose: [0.0106828, 0.00543301, -0.00176361, 0, 0, 0]}
probe:
  start_pose: [0.00227499, -0.000811118, -2.32595e-05, -0.0644505, -0.115149, 0.0475608]
targets:
  - pose: [0.00144013, -0.000617011, 0.000942577, -0.0547572, -0.0695036, 0.0735407]
features: [xg, yg, alpha, sqrt_a, l1, phi2]
normals: curved_line
estimator: {beta: 0.8, f0: 1.0e6, epsilon0: 1.0e-10, n_ls: 20}
excitation: {velocity: [0, -0.001, 0.0012, 0, 0, 0], iterations: 100}
contour_points: 400
control: {gain: 0.5, period: 0.04, max_iterations: 2000, tolerance: 1.0e-9}
imaging: contour
