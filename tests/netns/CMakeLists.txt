# Multi-host deployment, simulated with network namespaces and a veth pair (needs root: skips when
# not root, fails as root when the namespaces cannot be made). Separate processes per "host" (tests/netns/dds_netns_peer).
if(TARGET sonoservo_runtime)
  add_executable(dds_netns_peer dds_netns_peer.cpp)
  target_link_libraries(dds_netns_peer PRIVATE sonoservo_runtime)
  sonoservo_add_gtest(test_netns SOURCES test_netns.cpp LABELS dds netns)
  target_compile_definitions(test_netns PRIVATE SONOSERVO_NETNS_PEER="$<TARGET_FILE:dds_netns_peer>")
  add_dependencies(test_netns dds_netns_peer)
  if(TARGET sonoservo AND TARGET sonoservo_control_components)
    target_compile_definitions(test_netns PRIVATE SONOSERVO_EXECUTABLE="$<TARGET_FILE:sonoservo>"
                                                  SONOSERVO_NETNS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_dependencies(test_netns sonoservo)
  endif()
  # Namespace and veth names carry the test process's pid; each namespace pair is its own network
  # stack. The tests still hold the "realtime_graph" lock (label netns, sonoservo_add_gtest): they
  # run a servo graph in real time and must not share the 2 cores with another one.
endif()
