# sonoservo_runtime: vendor-neutral DDS transport (Fast DDS or Cyclone DDS, chosen at run time) and the
# component runtime (components, lifecycle, executors, container). See README.md.
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(Threads REQUIRED)

# DDS-free: malloc settings for frame-rate processes (containers, `sonoservo`, benchmarks).
add_library(sonoservo_steady_allocator src/steady_allocator.cpp)
target_include_directories(sonoservo_steady_allocator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(sonoservo_runtime
  src/vendor.cpp
  src/qos.cpp
  src/transport.cpp
  src/fastdds_participant_qos.cpp
  src/fastdds_transport.cpp
  src/cyclone_config.cpp
  src/cyclone_descriptors.cpp
  src/cyclone_sertype_probe.cpp
  src/cyclone_transport.cpp
  src/parameters.cpp
  src/executor.cpp
  src/fault_injection.cpp
  src/intra_process_bus.cpp
  src/component_context.cpp
  src/component.cpp
  src/component_registry.cpp
  src/container.cpp
  src/topic_rate.cpp
  src/topic_discovery.cpp
  src/message_format.cpp
  src/logger.cpp
  src/raw_message.cpp
)
target_include_directories(sonoservo_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_runtime
  PUBLIC sonoservo_idl_fastdds sonoservo_steady_allocator yaml-cpp Threads::Threads
  PRIVATE sonoservo_idl_cyclone CycloneDDS::ddsc)
