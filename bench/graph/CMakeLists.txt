# End-to-end latency of the component graph (real components, separate processes): not a Google
# Benchmark (it runs whole graphs in real time and reports percentiles); see the file's header.
if(TARGET sonoservo_perception_components AND TARGET sonoservo_control_components AND TARGET sonoservo_robot_component
   AND TARGET sonoservo_launch)
  add_executable(bench_graph_latency bench_graph_latency.cpp)
  target_link_libraries(bench_graph_latency PRIVATE sonoservo_runtime sonoservo_perception_components
                        sonoservo_control_components sonoservo_robot_component sonoservo_launch yaml-cpp
                        CLI11::CLI11)
  # Registrations live in the SHARED component libraries: keep them even though nothing is referenced.
  target_link_options(bench_graph_latency PRIVATE "LINKER:--no-as-needed")
  target_compile_definitions(bench_graph_latency PRIVATE
    SONOSERVO_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/bringup/scenarios/ellipsoid_model_l1.yaml"
    SONOSERVO_BRINGUP_DIR="${PROJECT_SOURCE_DIR}/bringup")
endif()
