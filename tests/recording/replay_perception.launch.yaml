# Perception and control without a simulator: segmentation, estimation and the servo on whatever
# arrives on probe/image, probe/geometry and probe/pose (here: `sonoservo play` of a recording; the
# launcher's mission sends the target). Used by test_recording_graph (ReplayedImagesDriveSegmentation).
scenario: ../graph/scenarios/ellipsoid_long_running.yaml
domain: 0
containers:
  - name: perception
    vendor: cyclonedds
    components:
      - {type: segmentation, name: segmentation, parameters: {scenario: $(scenario)}}
      - {type: estimation, name: estimation, parameters: {scenario: $(scenario)}}
      - {type: servo, name: servo, parameters: {scenario: $(scenario)}}
