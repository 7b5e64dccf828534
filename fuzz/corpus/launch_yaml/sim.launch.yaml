# Default demo: the whole simulated graph in one container (Fast DDS; in-process delivery between
# the components, DDS on loopback for tools such as `sonoservo topic`).
#   build/bin/sonoservo launch bringup/sim.launch.yaml --out out/launch
scenario: scenarios/ellipsoid_model_l1.yaml
domain: 0
containers:
  - name: sim
    vendor: fastdds
    components:
      - {type: sim_robot, name: robot, realtime: true, parameters: {scenario: $(scenario)}}
      - {type: imaging, name: imaging, parameters: {scenario: $(scenario)}}
      - {type: segmentation, name: segmentation, parameters: {scenario: $(scenario)}}
      - {type: estimation, name: estimation, parameters: {scenario: $(scenario)}}
      - {type: servo, name: servo, parameters: {scenario: $(scenario)}}
      - {type: command_streamer, name: command_streamer, realtime: true, parameters: {rate: 500.0}}
