# Multi-host test, host B (network namespace B): control on Cyclone DDS and the robot on Fast DDS;
# `sonoservo launch` here also runs the mission. Perception runs on host A.
scenario: ../graph/scenarios/ellipsoid_fast.yaml
domain: 0
containers:
  - name: control
    vendor: cyclonedds
    components:
      - {type: servo, name: servo, parameters: {scenario: $(scenario)}}
      - {type: command_streamer, name: command_streamer, realtime: true, parameters: {rate: 500.0}}
  - name: robot
    vendor: fastdds
    components:
      - {type: sim_robot, name: robot, realtime: true, parameters: {scenario: $(scenario)}}
