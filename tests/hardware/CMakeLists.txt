# Hardware tests (DDS-free): the device lifecycle, the simulated probe driver and the simulated robot.
sonoservo_add_gtest(test_hardware
  SOURCES test_simulated_probe.cpp test_simulated_robot.cpp
  LIBS sonoservo_hardware_simulated sonoservo_phantom
  LABELS hardware)
