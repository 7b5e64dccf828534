description: >
  The demo: B1's ellipsoid 45 mm under the skin, seen on rendered B-mode images (a linear probe,
  50 x 80 mm below the face, speckle fixed in the tissue, the polar snake in the loop), in contact
  with vy under force control as in the thesis's experiments (METHOD 10.4). The probe starts 2 mm
  above the skin (its first images are black: no acoustic coupling), approaches along +Y until it
  presses 2 N, then vision (S5a, model normals) drives vx, vz, wx, wy, wz and the robot's force
  loop drives vy. Elastic tissue of 1000 N/m with damping, a force sensor with 0.05 N of noise.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0.045, 0, 0, 0, 0]}
probe:
  start_pose: [0.003, -0.002, 0.004, 0.08, -0.1, 0.02]
targets:
  - pose: [0, 0.002, 0, 0, 0.05, 0]
features: [xg, yg, alpha, sqrt_a, l1]
normals: model
contour_points: 400
control: {gain: 0.7, period: 0.04, max_iterations: 300, tolerance: 1.0e-3}
imaging: bmode
capture: image
probe_image: {width: 0.05, depth: 0.08, pixels: [400, 640], origin: [-0.025, 0.0], seed: 3}
contact:
  plane: {point: [0, 0, 0], normal: [0, -1, 0]}
  stiffness: 1000
  damping: 10
force_sensor: {rate: 1000, force_noise: 0.05, torque_noise: 0.002, seed: 3}
force: {axis: y, desired: 2.0, gain: 0.01, max: 6.0}
