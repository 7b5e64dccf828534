# `cmake --install <build> [--prefix P]`: a self-contained, relocatable sonoservo under P.
#   bin/         sonoservo (CLI: sim, inspect, features, launch, container, topic), sonoservo_volume
#   lib/         every SHARED library of the project (the component libraries: perception, robot,
#                control, launch/mission; any other shared project library joins automatically)
#   share/sonoservo/bringup/   launch files (*.launch.yaml), scenarios/, phantoms/, dds/ (the
#                loopback profiles for external DDS tools), laid out as bringup/ in the source tree,
#                so a launch file's `scenario: scenarios/...` (relative to the launch file) still holds
#   share/sonoservo/idl/       the message IDL files (for other programs on the graph)
# (lib and share are CMAKE_INSTALL_LIBDIR / CMAKE_INSTALL_DATADIR, GNUInstallDirs.) The component
# libraries are linked into `sonoservo` (no dlopen): RUNPATH $ORIGIN/../lib on the executables and
# $ORIGIN on the libraries find them in the prefix without LD_LIBRARY_PATH, wherever it is moved.
# The build tree keeps its own absolute build RPATH. tests/install checks all of it.
include(GNUInstallDirs)

# Called once, at the end of the top-level CMakeLists, when every target exists.
function(sonoservo_install)
  file(RELATIVE_PATH bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})

  # Shared libraries of the shipped code (not those of tests, benchmarks or fuzzers).
  sonoservo_collect_targets(${PROJECT_SOURCE_DIR} targets)
  set(libraries "")
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    get_target_property(dir ${target} SOURCE_DIR)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${dir})
    if(type MATCHES "^(SHARED_LIBRARY|MODULE_LIBRARY)$" AND NOT rel MATCHES "^(tests|bench|fuzz)(/|$)")
      list(APPEND libraries ${target})
    endif()
  endforeach()
  if(libraries)
    set_target_properties(${libraries} PROPERTIES INSTALL_RPATH "$ORIGIN")
    install(TARGETS ${libraries} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()

  set(executables "")
  foreach(target sonoservo sonoservo_volume)
    if(TARGET ${target})
      list(APPEND executables ${target})
    endif()
  endforeach()
  if(executables)
    set_target_properties(${executables} PROPERTIES INSTALL_RPATH "$ORIGIN/${bin_to_lib}")
    install(TARGETS ${executables} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()

  install(DIRECTORY ${PROJECT_SOURCE_DIR}/bringup/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sonoservo/bringup)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/idl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sonoservo/idl
          FILES_MATCHING PATTERN "*.idl")
endfunction()
