phantom:
  shapes:
    - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0.045, 0, 0, 0, 0]}
probe: {start_pose: [0.003, -0.002, 0.004, 0.08, -0.1, 0.02]}
targets: [{pose: [0, 0.002, 0, 0, 0.05, 0]}]
features: [xg, yg, alpha, sqrt_a, l1]
sections: 1
control: {gain: 0.7, period: 0.04, max_iterations: 60, tolerance: 1.0e-3, stall_frames: 20, stall_ratio: 0.8}
motion: {type: waypoints, times: [0.2, 0.6, 1.0], poses: [[0, 0, 0, 0, 0, 0], [0.002, 0, 0.001, 0, 0.01, 0], [0, 0, 0, 0, 0, 0]], centre: [0, 0.045, 0]}
compensation: {type: kalman, process_sigma: 2.0, measurement_sigma: 0.1}
