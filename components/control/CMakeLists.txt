# Control: the servo (features, interaction matrix, control law and target state machine at frame
# rate) and the command streamer (robot-rate command stream): thin component wrappers over the
# DDS-free pipeline (components/pipeline).
if(TARGET sonoservo_runtime)
  # SHARED so that the SONOSERVO_REGISTER_COMPONENT registrations survive linking.
  add_library(sonoservo_control_components SHARED
    src/message_conversion.cpp
    src/servo_component.cpp
    src/command_streamer_component.cpp)
  target_include_directories(sonoservo_control_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(sonoservo_control_components PUBLIC sonoservo_runtime sonoservo_pipeline sonoservo_config
                                                     sonoservo_graph)  # its headers use them
endif()
