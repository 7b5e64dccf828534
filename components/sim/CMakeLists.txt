# sonoservo_sim: the DDS-free simulated servo loop behind `sonoservo sim` (scenario files,
# perception stages, results and plots).
find_package(nlohmann_json REQUIRED)
add_library(sonoservo_sim
  src/yaml_fields.cpp
  src/scenario.cpp
  src/perception.cpp
  src/servo_settings.cpp
  src/scenario_target.cpp
  src/servo_simulation.cpp
  src/result_files.cpp
  src/plots.cpp)
target_include_directories(sonoservo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_sim PUBLIC sonoservo_core sonoservo_phantom sonoservo_pipeline yaml-cpp
                                    PRIVATE nlohmann_json::nlohmann_json PkgConfig::PLPLOT)

# Model-free normals for the simulator, when the estimation library is in the build.
if(TARGET sonoservo_estimation)
  add_library(sonoservo_estimation_sim modes/src/model_free_provider.cpp)
  target_include_directories(sonoservo_estimation_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/modes/include)
  target_link_libraries(sonoservo_estimation_sim PUBLIC sonoservo_sim sonoservo_estimation)
endif()

# `imaging: bmode` for the simulator, when the imaging and probe libraries are in the build.
if(TARGET sonoservo_imaging AND TARGET sonoservo_hardware_simulated)
  add_library(sonoservo_imaging_sim modes/src/imaging_modes.cpp modes/src/imaging_settings.cpp
                                    modes/src/bmode_sensor.cpp modes/src/binary_sensor.cpp)
  target_include_directories(sonoservo_imaging_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/modes/include)
  target_link_libraries(sonoservo_imaging_sim PUBLIC sonoservo_sim sonoservo_imaging sonoservo_hardware_simulated)
endif()
