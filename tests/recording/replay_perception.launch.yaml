# Perception without a simulator: segmentation and estimation on whatever arrives on probe/image,
# probe/geometry and robot/probe_pose (here: `sonoservo play` of a recording). Used by
# test_recording_graph (ReplayedImagesDriveSegmentation).
scenario: ../graph/scenarios/ellipsoid_long_running.yaml
domain: 0
containers:
  - name: perception
    vendor: cyclonedds
    components:
      - {type: segmentation, name: segmentation, parameters: {scenario: $(scenario)}}
