# sonoservo_config: scenario files parsed once into typed settings (world, servo, targets). The only
# reader of scenario YAML; no YAML node or selector string leaves it. No DDS, no simulator.
add_library(sonoservo_config
  src/yaml_fields.cpp
  src/names.cpp
  src/servo_parsers.cpp
  src/world_parsers.cpp
  src/motion_parser.cpp
  src/world_settings.cpp
  src/scenario.cpp)
target_include_directories(sonoservo_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_config PUBLIC sonoservo_core sonoservo_phantom sonoservo_estimation sonoservo_imaging
                                              yaml-cpp)
