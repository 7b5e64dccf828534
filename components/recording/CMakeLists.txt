# sonoservo_recording: `sonoservo record` and `sonoservo play` (issue #14). Moves CDR bytes between
# the DDS graph (runtime, raw samples) and MCAP files (sonoservo_mcap) in rosbag2's layout.
add_library(sonoservo_recording
  src/ros2_layout.cpp
  src/recorder.cpp
  src/player.cpp
  src/offline.cpp
)
target_include_directories(sonoservo_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_recording PUBLIC sonoservo_mcap sonoservo_runtime
                      PRIVATE sonoservo_idl_ros2msg yaml-cpp
                              # the offline mode: the graph's pipeline objects on recorded frames
                              sonoservo_pipeline sonoservo_graph sonoservo_results sonoservo_config ${OpenCV_LIBS})
