# Recording and replay (issue #14): the MCAP format, and the record / play commands against a graph.
# DDS tests here use domain offsets 80-82 (tests/support/sonoservo/test/test_domain.hpp).
if(TARGET sonoservo_mcap)
  sonoservo_add_gtest(test_mcap SOURCES test_mcap.cpp LIBS sonoservo_mcap LABELS recording)
endif()

# Against running graphs, through the `sonoservo` executable, with the npm oracles of tests/node
# (installed by tools/setup/install-node-tools.sh, which the test command runs).
find_program(SONOSERVO_NODE_EXECUTABLE node)
if(TARGET sonoservo AND TARGET sonoservo_recording AND SONOSERVO_NODE_EXECUTABLE)
  find_package(nlohmann_json REQUIRED)
  sonoservo_add_gtest(test_recording_graph SOURCES test_recording_graph.cpp
                      LIBS sonoservo_mcap sonoservo_runtime nlohmann_json::nlohmann_json Eigen3::Eigen LABELS "recording;dds;e2e")
  target_compile_definitions(test_recording_graph PRIVATE
    SONOSERVO_EXECUTABLE="$<TARGET_FILE:sonoservo>"
    SONOSERVO_NODE="${SONOSERVO_NODE_EXECUTABLE}"
    SONOSERVO_NODE_TOOLS="${PROJECT_SOURCE_DIR}/tests/node"
    SONOSERVO_BRINGUP_DIR="${PROJECT_SOURCE_DIR}/bringup"
    SONOSERVO_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/graph/scenarios"
    SONOSERVO_RECORDING_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_recording_graph sonoservo)
endif()
