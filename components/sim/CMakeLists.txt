# sonoservo_sim: the DDS-free simulated servo loop behind `sonoservo sim`: a virtual-clock driver of
# the pipeline (perception stages of the simulated world); the results it reports are
# sonoservo_results'..
add_library(sonoservo_sim
  src/perception.cpp
  src/probe_motion.cpp
  src/servo_simulation.cpp)
target_include_directories(sonoservo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_sim PUBLIC sonoservo_core sonoservo_phantom sonoservo_config sonoservo_pipeline
                                           sonoservo_results sonoservo_hardware_simulated)

# Model-free normals for the simulator, when the estimation library is in the build.
if(TARGET sonoservo_estimation)
  add_library(sonoservo_estimation_sim modes/src/model_free_provider.cpp)
  target_include_directories(sonoservo_estimation_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/modes/include)
  target_link_libraries(sonoservo_estimation_sim PUBLIC sonoservo_sim sonoservo_estimation)
endif()

# `imaging: bmode` for the simulator, when the imaging and probe libraries are in the build.
if(TARGET sonoservo_imaging AND TARGET sonoservo_hardware_simulated)
  add_library(sonoservo_imaging_sim modes/src/imaging_modes.cpp modes/src/image_sensor.cpp)
  target_include_directories(sonoservo_imaging_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/modes/include)
  target_link_libraries(sonoservo_imaging_sim PUBLIC sonoservo_sim sonoservo_imaging sonoservo_hardware_simulated)
endif()
