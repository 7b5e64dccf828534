# Multi-host test, host A (network namespace A): the perception container only, on Fast DDS.
# The scenario is the end-to-end test scenario (B1, gain 2, tolerance 1e-3, about 3 s).
scenario: ../graph/scenarios/ellipsoid_fast.yaml
domain: 0
containers:
  - name: perception
    vendor: fastdds
    components:
      - {type: imaging, name: imaging, parameters: {scenario: $(scenario)}}
      - {type: segmentation, name: segmentation, parameters: {scenario: $(scenario)}}
      - {type: estimation, name: estimation, parameters: {scenario: $(scenario)}}
