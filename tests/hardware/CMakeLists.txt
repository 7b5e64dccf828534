# Hardware tests (DDS-free): the device lifecycle, the simulated probe driver and the simulated robot,
# the contact body and the force/torque sensor.
sonoservo_add_gtest(test_hardware
  SOURCES test_simulated_probe.cpp test_simulated_robot.cpp test_contact.cpp
  LIBS sonoservo_hardware_simulated sonoservo_phantom
  LABELS hardware)
