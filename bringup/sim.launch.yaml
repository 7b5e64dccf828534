# Default demo: the whole simulated graph in one container (Fast DDS; in-process delivery between
# the components, DDS on loopback for tools such as `sonoservo topic`). Its scenario runs in contact
# on B-mode images, vy under the robot's force loop, as the thesis's experiments do.
#   build/bin/sonoservo launch bringup/sim.launch.yaml --out out/launch
scenario: scenarios/ellipsoid_contact_bmode.yaml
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
