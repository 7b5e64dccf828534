# Launch: launch files (parsing, substitutions, validation), child processes, and the mission /
# recorder the launcher runs. The first three are DDS-free (sonoservo_launch); the mission's DDS
# component is sonoservo_launch_components (SHARED so its registration survives).
add_library(sonoservo_launch STATIC
  src/launch_file.cpp
  src/child_process.cpp
  src/mission_recorder.cpp)
target_include_directories(sonoservo_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_launch PUBLIC yaml-cpp sonoservo_config sonoservo_pipeline sonoservo_results
                                       PRIVATE sonoservo_hardware_simulated)

if(TARGET sonoservo_runtime)
  add_library(sonoservo_launch_components SHARED src/mission_component.cpp)
  target_link_libraries(sonoservo_launch_components PUBLIC sonoservo_launch sonoservo_runtime PRIVATE sonoservo_graph)
  # s* through the graph's own probe and segmentation (mission parameter capture: graph).
  if(TARGET sonoservo_perception_components)
    target_link_libraries(sonoservo_launch_components PRIVATE sonoservo_perception_components)
    target_compile_definitions(sonoservo_launch_components PRIVATE SONOSERVO_HAVE_GRAPH_CAPTURE=1)
  endif()
endif()
