# sonoservo_probe_sim: the probe-driver interface and the simulated probes (binary, B-mode, volume).
add_library(sonoservo_probe_sim
  src/binary_probe.cpp
  src/bmode_probe.cpp
  src/volume_probe.cpp
)
target_include_directories(sonoservo_probe_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_probe_sim PUBLIC sonoservo_imaging sonoservo_core opencv_core PRIVATE opencv_imgproc)
