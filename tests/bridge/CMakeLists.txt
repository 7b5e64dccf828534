# The live bridge (issue #14): the Foxglove WebSocket protocol, and `sonoservo bridge` against a running
# graph with the npm Foxglove client and the live page in headless chromium (tests/node).
# DDS domain offset 81 (tests/support/sonoservo/test/test_domain.hpp, shared with tests/recording's
# cyclonedds record test: both are e2e and hold the realtime_graph lock, so never run together).
if(TARGET sonoservo_bridge)
  find_package(nlohmann_json REQUIRED)
  sonoservo_add_gtest(test_foxglove_protocol SOURCES test_foxglove_protocol.cpp
                      LIBS sonoservo_bridge nlohmann_json::nlohmann_json LABELS bridge)
endif()
find_program(SONOSERVO_NODE_EXECUTABLE node)
find_program(SONOSERVO_CHROMIUM chromium)
if(TARGET sonoservo AND TARGET sonoservo_bridge AND SONOSERVO_NODE_EXECUTABLE)
  if(NOT SONOSERVO_CHROMIUM)
    message(WARNING "chromium not found: test_bridge_graph's live page check will fail (tools/setup/install-deps.sh installs it)")
  endif()
  sonoservo_add_gtest(test_bridge_graph SOURCES test_bridge_graph.cpp
                      LIBS nlohmann_json::nlohmann_json Eigen3::Eigen sonoservo_runtime LABELS "bridge;dds;e2e")
  target_compile_definitions(test_bridge_graph PRIVATE
    SONOSERVO_EXECUTABLE="$<TARGET_FILE:sonoservo>"
    SONOSERVO_NODE="${SONOSERVO_NODE_EXECUTABLE}"
    SONOSERVO_NODE_TOOLS="${PROJECT_SOURCE_DIR}/tests/node"
    SONOSERVO_BRINGUP_DIR="${PROJECT_SOURCE_DIR}/bringup"
    SONOSERVO_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/graph/scenarios")
  add_dependencies(test_bridge_graph sonoservo)
endif()
