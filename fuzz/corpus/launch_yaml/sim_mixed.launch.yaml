# Three containers as separate processes on two DDS vendors: perception and robot on Fast DDS,
# control on Cyclone DDS (all on loopback).
#   build/bin/sonoservo launch bringup/sim_mixed.launch.yaml [--scenario FILE] [--domain N]
scenario: scenarios/ellipsoid_model_l1.yaml
domain: 0
containers:
  - name: perception
    vendor: fastdds
    components:
      - {type: imaging, name: imaging, parameters: {scenario: $(scenario)}}
      - {type: segmentation, name: segmentation, parameters: {scenario: $(scenario)}}
      - {type: estimation, name: estimation, parameters: {scenario: $(scenario)}}
  - name: control
    vendor: cyclonedds
    components:
      - {type: servo, name: servo, parameters: {scenario: $(scenario)}}
      - {type: command_streamer, name: command_streamer, realtime: true, parameters: {rate: 500.0}}
  - name: robot
    vendor: fastdds
    components:
      - {type: sim_robot, name: robot, realtime: true, parameters: {scenario: $(scenario)}}
