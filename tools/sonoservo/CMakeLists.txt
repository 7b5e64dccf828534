# The `sonoservo` command-line tool: one executable, one file per subcommand.
find_package(nlohmann_json REQUIRED)
add_executable(sonoservo main.cpp section_json.cpp contour_csv.cpp cmd_inspect.cpp cmd_features.cpp cmd_sim.cpp cmd_campaign.cpp
                         run_report.cpp)
target_link_libraries(sonoservo PRIVATE sonoservo_campaign sonoservo_sim sonoservo_results sonoservo_config sonoservo_phantom sonoservo_core CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
# Frame-rate buffers reused instead of page-faulted each frame (runtime/steady_allocator.hpp).
if(TARGET sonoservo_steady_allocator)
  target_link_libraries(sonoservo PRIVATE sonoservo_steady_allocator)
  target_compile_definitions(sonoservo PRIVATE HAVE_SONOSERVO_STEADY_ALLOCATOR=1)
endif()
# Optional modes register themselves when their libraries are in the build.
foreach(optional sonoservo_estimation_sim sonoservo_imaging_sim)
  if(TARGET ${optional})
    target_link_libraries(sonoservo PRIVATE ${optional})
    string(TOUPPER ${optional} flag)
    target_compile_definitions(sonoservo PRIVATE HAVE_${flag}=1)
  endif()
endforeach()

# The DDS component graph: launch / container / topic, when the runtime is in the build. The
# component libraries are SHARED, so their registrations survive linking.
if(TARGET sonoservo_runtime AND TARGET sonoservo_launch_components)
  target_sources(sonoservo PRIVATE graph_host.cpp cmd_launch.cpp cmd_container.cpp cmd_topic.cpp)
  target_link_libraries(sonoservo PRIVATE sonoservo_runtime sonoservo_launch sonoservo_launch_components)
  target_compile_definitions(sonoservo PRIVATE HAVE_SONOSERVO_GRAPH=1)
  # Nothing references the component libraries by symbol: keep them as dependencies anyway.
  target_link_options(sonoservo PRIVATE "LINKER:--no-as-needed")
  foreach(components sonoservo_control_components sonoservo_perception_components sonoservo_robot_component)
    if(TARGET ${components})
      target_link_libraries(sonoservo PRIVATE ${components})
    endif()
  endforeach()
  if(TARGET sonoservo_recording)
    target_sources(sonoservo PRIVATE cmd_record.cpp cmd_play.cpp)
    target_link_libraries(sonoservo PRIVATE sonoservo_recording)
    target_compile_definitions(sonoservo PRIVATE HAVE_SONOSERVO_RECORDING=1)
  endif()
  if(TARGET sonoservo_bridge)
    target_sources(sonoservo PRIVATE cmd_bridge.cpp)
    target_link_libraries(sonoservo PRIVATE sonoservo_bridge)
    target_compile_definitions(sonoservo PRIVATE HAVE_SONOSERVO_BRIDGE=1)
  endif()
endif()
