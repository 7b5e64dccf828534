# The `sonoservo` command-line tool: one executable, one file per subcommand.
find_package(nlohmann_json REQUIRED)
add_executable(sonoservo main.cpp section_json.cpp contour_csv.cpp cmd_inspect.cpp cmd_features.cpp cmd_sim.cpp)
target_link_libraries(sonoservo PRIVATE sonoservo_sim sonoservo_phantom sonoservo_core CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
# Optional modes register themselves when their libraries are in the build.
foreach(optional sonoservo_estimation_sim sonoservo_imaging_sim)
  if(TARGET ${optional})
    target_link_libraries(sonoservo PRIVATE ${optional})
    string(TOUPPER ${optional} flag)
    target_compile_definitions(sonoservo PRIVATE HAVE_${flag}=1)
  endif()
endforeach()
install(TARGETS sonoservo RUNTIME DESTINATION bin)
