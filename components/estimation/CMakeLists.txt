# sonoservo_estimation: DDS-free model-free normal estimation (METHOD 9, 12.1-12.2).
add_library(sonoservo_estimation
  src/parameters.cpp
  src/status.cpp
  src/image_tangent.cpp
  src/resampling.cpp
  src/odometry.cpp
  src/normal_estimator.cpp
  src/normal_guard.cpp
  src/normal_outliers.cpp
  src/model_free_normals.cpp)
target_include_directories(sonoservo_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_estimation PUBLIC sonoservo_core Eigen3::Eigen)
