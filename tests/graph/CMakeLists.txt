# The component graph (issue #4): launch files, the servo and
# streamer components in containers (both vendors), and end-to-end runs of the launch files.
# DDS tests use domains 200-224: offsets 50-74 of tests/support/sonoservo/test/test_domain.hpp.
find_package(nlohmann_json REQUIRED)
set(graph_defs SONOSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/bringup/scenarios"
               SONOSERVO_BRINGUP_DIR="${PROJECT_SOURCE_DIR}/bringup"
               SONOSERVO_TEST_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

if(TARGET sonoservo_launch)
  sonoservo_add_gtest(test_launch_file SOURCES test_launch_file.cpp LIBS sonoservo_launch LABELS graph)
  target_compile_definitions(test_launch_file PRIVATE ${graph_defs})
endif()
if(TARGET sonoservo_launch_components)
  # DDS domain offset 67 (graphDomain(17)).
  sonoservo_add_gtest(test_mission_component SOURCES test_mission_component.cpp
                      LIBS sonoservo_launch_components sonoservo_graph LABELS "graph;dds")
  target_compile_definitions(test_mission_component PRIVATE ${graph_defs})
  target_link_options(test_mission_component PRIVATE "LINKER:--no-as-needed")
endif()
if(TARGET sonoservo_control_components)
  sonoservo_add_gtest(test_control_components SOURCES test_control_components.cpp
                      LIBS sonoservo_control_components LABELS "graph;dds")
  target_compile_definitions(test_control_components PRIVATE ${graph_defs})
  target_link_options(test_control_components PRIVATE "LINKER:--no-as-needed")
endif()
# End to end through the `sonoservo` executable (separate processes, as a user runs it).
if(TARGET sonoservo AND TARGET sonoservo_launch_components AND TARGET sonoservo_perception_components
   AND TARGET sonoservo_robot_component)
  sonoservo_add_gtest(test_graph_e2e SOURCES test_graph_e2e.cpp LIBS sonoservo_runtime sonoservo_core nlohmann_json::nlohmann_json
                      LABELS "graph;dds;e2e")
  target_compile_definitions(test_graph_e2e PRIVATE ${graph_defs} SONOSERVO_EXECUTABLE="$<TARGET_FILE:sonoservo>")
  add_dependencies(test_graph_e2e sonoservo)
endif()

# Contact and force control end to end (bringup/scenarios/ellipsoid_contact_force.yaml and a fault).
if(TARGET sonoservo AND TARGET sonoservo_launch_components AND TARGET sonoservo_perception_components
   AND TARGET sonoservo_robot_component)
  sonoservo_add_gtest(test_graph_contact SOURCES test_graph_contact.cpp LIBS sonoservo_runtime sonoservo_core nlohmann_json::nlohmann_json
                      LABELS "graph;dds;e2e")
  target_compile_definitions(test_graph_contact PRIVATE ${graph_defs} SONOSERVO_EXECUTABLE="$<TARGET_FILE:sonoservo>")
  add_dependencies(test_graph_contact sonoservo)
endif()

# Fault injection end to end: image loss, late poses, a stalled stage, killed and respawned containers.
if(TARGET sonoservo AND TARGET sonoservo_launch_components AND TARGET sonoservo_perception_components
   AND TARGET sonoservo_robot_component)
  sonoservo_add_gtest(test_graph_faults SOURCES test_graph_faults.cpp LIBS sonoservo_runtime sonoservo_core nlohmann_json::nlohmann_json
                      LABELS "graph;dds;e2e")
  target_compile_definitions(test_graph_faults PRIVATE ${graph_defs} SONOSERVO_EXECUTABLE="$<TARGET_FILE:sonoservo>")
  add_dependencies(test_graph_faults sonoservo)
endif()

# Plain vendor programs (tools/interop, no project code) against a running graph.
if(TARGET sonoservo AND TARGET interop_cyclone_graph AND TARGET interop_fastdds_graph)
  sonoservo_add_gtest(test_graph_interop SOURCES test_graph_interop.cpp LIBS sonoservo_launch LABELS "graph;dds;e2e")
  target_compile_definitions(test_graph_interop PRIVATE
    SONOSERVO_EXECUTABLE="$<TARGET_FILE:sonoservo>"
    SONOSERVO_INTEROP_CYCLONE_GRAPH="$<TARGET_FILE:interop_cyclone_graph>"
    SONOSERVO_INTEROP_FASTDDS_GRAPH="$<TARGET_FILE:interop_fastdds_graph>"
    SONOSERVO_BRINGUP_DIR="${PROJECT_SOURCE_DIR}/bringup"
    SONOSERVO_BRINGUP_DDS_DIR="${PROJECT_SOURCE_DIR}/bringup/dds"
    SONOSERVO_TEST_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/scenarios/ellipsoid_fast.yaml")
  add_dependencies(test_graph_interop sonoservo interop_cyclone_graph interop_fastdds_graph)
endif()
