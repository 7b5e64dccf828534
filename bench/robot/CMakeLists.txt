# Force-loop period jitter (issue #12): the sim_robot component under force control in real time;
# not a Google Benchmark (it reports percentiles of a real-time loop); see the file's header.
if(TARGET sonoservo_robot_component AND TARGET sonoservo_graph)
  add_executable(bench_force_loop bench_force_loop.cpp)
  target_link_libraries(bench_force_loop PRIVATE sonoservo_robot_component sonoservo_graph sonoservo_runtime CLI11::CLI11)
  target_link_options(bench_force_loop PRIVATE "LINKER:--no-as-needed")  # the component's registration
  target_compile_definitions(bench_force_loop PRIVATE
    SONOSERVO_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/bringup/scenarios/ellipsoid_contact_force.yaml")
endif()
