# Control: the servo (features, interaction matrix, control law and target state machine at frame
# rate) and the command streamer (robot-rate command stream). core/ is DDS-free and unit-tested
# without DDS; src/ holds the thin component wrappers.
add_library(sonoservo_control_core STATIC
  core/src/servo_state_machine.cpp
  core/src/target_capture.cpp
  core/src/command_shaper.cpp
  core/src/servo_settings.cpp)
target_include_directories(sonoservo_control_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(sonoservo_control_core PUBLIC sonoservo_core sonoservo_phantom sonoservo_sim)

if(TARGET sonoservo_runtime)
  # SHARED so that the SONOSERVO_REGISTER_COMPONENT registrations survive linking.
  add_library(sonoservo_control_components SHARED
    src/message_conversion.cpp
    src/servo_component.cpp
    src/command_streamer_component.cpp)
  target_include_directories(sonoservo_control_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(sonoservo_control_components PUBLIC sonoservo_runtime sonoservo_control_core
                                                     sonoservo_message_conversions)  # its headers use them
endif()
