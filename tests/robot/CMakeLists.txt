# Robot tests: the robot loop over the simulated robot (DDS-free) and, with DDS, the sim_robot
# component in containers.
sonoservo_add_gtest(test_robot_sim
  SOURCES test_robot_loop.cpp
  LIBS sonoservo_robot_core sonoservo_hardware_simulated
  LABELS robot)

if(TARGET sonoservo_robot_component)
  # DDS domains 190-193 (graph_test_support.hpp); the tests of this binary share them, so they never
  # run at the same time (RESOURCE_LOCK), but may run beside other binaries' tests.
  add_executable(test_robot_component test_sim_robot_component.cpp)
  target_link_libraries(test_robot_component PRIVATE sonoservo_robot_component sonoservo_graph
                                                     GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_robot_component PRIVATE
    SONOSERVO_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/bringup/scenarios")
  gtest_discover_tests(test_robot_component DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS robot RESOURCE_LOCK sonoservo_graph_domains_190_193)
endif()
