# sonoservo_pipeline: the DDS-free per-frame servo pipeline both drivers run, the simulated loop
# (components/sim) and the graph's components (perception, control, robot): the servo state
# machine, target capture, the model-free normal stage per section, the stamp-keyed pose cache and
# the robot-rate command shaper. No DDS, no YAML (it takes the typed configuration), no simulator.
add_library(sonoservo_pipeline STATIC
  src/servo_state_machine.cpp
  src/motion_feedforward.cpp
  src/target_capture.cpp
  src/section_normals.cpp
  src/pose_cache.cpp
  src/frame_assembler.cpp
  src/command_shaper.cpp
  src/settings_from_config.cpp
  src/image_segmenter.cpp
  src/scenario_target.cpp)
target_include_directories(sonoservo_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_pipeline PUBLIC sonoservo_core sonoservo_phantom sonoservo_estimation sonoservo_imaging sonoservo_config)
