# Perception component tests (imaging, segmentation, estimation) in containers on both vendors.
if(TARGET sonoservo_perception_components)
  # DDS domains 194-199 (graph_test_support.hpp); the tests of this binary share them, so they never
  # run at the same time (RESOURCE_LOCK), but may run beside other binaries' tests.
  add_executable(test_perception_components test_perception_components.cpp)
  target_link_libraries(test_perception_components PRIVATE
    sonoservo_perception_components sonoservo_robot_component sonoservo_graph
    sonoservo_sim sonoservo_imaging_sim sonoservo_estimation_sim sonoservo_hardware_simulated sonoservo_imaging sonoservo_phantom GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_perception_components PRIVATE
    SONOSERVO_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/bringup/scenarios")
  gtest_discover_tests(test_perception_components DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS perception RESOURCE_LOCK sonoservo_graph_domains_194_199)
endif()
if(TARGET sonoservo_graph)
  sonoservo_add_gtest(test_message_conversions SOURCES test_message_conversions.cpp
                      LIBS sonoservo_graph LABELS perception)
endif()
