# sonoservo_core: the DDS-free mathematics of the method (METHOD 1-6).
add_library(sonoservo_core
  src/pose.cpp
  src/contour.cpp
  src/image_geometry.cpp
  src/moments.cpp
  src/moment_interaction.cpp
  src/features.cpp
  src/feature_set.cpp
  src/control_law.cpp
  src/force_loop.cpp
  src/object_motion.cpp
  src/motion_compensation.cpp)
target_include_directories(sonoservo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_core PUBLIC Eigen3::Eigen)
