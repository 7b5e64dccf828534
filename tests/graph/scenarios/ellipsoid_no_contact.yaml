description: >
  The graph's force-loop fault path: the skin lies 60 mm below the probe but the approach may
  travel only 10 mm, so the robot's force loop gives up ("no contact force after 10 mm") and rests;
  the mission ends the run failed with that reason.
phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0.105, 0, 0, 0, 0]}
probe:
  start_pose: [0, 0, 0, 0, 0, 0]
targets:
  - pose: [0, 0.062, 0, 0, 0.05, 0]
features: [xg, yg, alpha, sqrt_a, l1]
normals: model
control: {gain: 0.7, period: 0.04, max_iterations: 100, tolerance: 1.0e-5}
contact:
  plane: {point: [0, 0.06, 0], normal: [0, -1, 0]}
  stiffness: 1000
force_sensor: {rate: 1000, force_noise: 0.05, seed: 3}
force: {axis: y, desired: 2.0, max: 6.0, approach_speed: 0.01, approach_distance: 0.01}
