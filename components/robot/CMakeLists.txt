# The robot: core/ is the DDS-free control loop over a hardware::RobotDriver (read -> shape ->
# write, watchdog, faults), unit-tested without DDS; src/ is the component that moves data between
# DDS and that loop, registered as `sim_robot` with the simulated robot.
add_library(sonoservo_robot_core STATIC core/src/robot_loop.cpp)
target_include_directories(sonoservo_robot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(sonoservo_robot_core PUBLIC sonoservo_hardware)

if(TARGET sonoservo_runtime)
  # SHARED so that the SONOSERVO_REGISTER_COMPONENT registration is kept (runtime README).
  add_library(sonoservo_robot_component SHARED src/robot_driver_component.cpp src/sim_robot_component.cpp)
  target_include_directories(sonoservo_robot_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(sonoservo_robot_component
    PUBLIC sonoservo_runtime sonoservo_robot_core
    PRIVATE sonoservo_hardware_simulated sonoservo_graph sonoservo_config)
  # Nothing references a component library's symbols directly (components are created by name), so
  # a linker with --as-needed would drop it: keep it on the link line of whoever links it.
  target_link_options(sonoservo_robot_component INTERFACE "LINKER:--no-as-needed")
endif()
