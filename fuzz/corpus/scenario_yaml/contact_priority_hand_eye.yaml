description: >
  B1's ellipsoid 45 mm under the skin, imaged in contact, with one axis under force control (METHOD
  10.4, the thesis's experiments): the probe starts 2 mm above the skin, approaches along +Y until it
  presses 2 N, then vision (S5a, model normals, exact sections) drives vx, vz, wx, wy, wz and a
  proportional force loop at 1 kHz drives vy. Elastic tissue of 1000 N/m (2 N: 2 mm deep), a
  force sensor with 0.05 N of noise. The tolerance is 1e-5: the force loop moves the depth by the
  sensor's noise (~1 um), a floor of a few um on yg that vision, without vy, cannot remove.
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
control: {gain: 0.7, period: 0.04, max_iterations: 600, tolerance: 1.0e-5}
contact:
  plane: {point: [0, 0, 0], normal: [0, -1, 0]}
  stiffness: 1000
  damping: 10
force_sensor: {rate: 1000, force_noise: 0.05, torque_noise: 0.002, seed: 3}
force: {axis: y, desired: 2.0, gain: 0.01, max: 6.0, priority: {above: 1.0, below: 0.3}}
hand_eye: {flange_T_probe: [0, 0, 0.12, 0, 0, 0], error: [0.002, 0, 0, 0, 0.02, 0]}
