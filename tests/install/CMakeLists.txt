# `cmake --install` into a fresh temporary prefix, then the installed tree on its own (label
# install): `sonoservo sim` on an installed scenario, and the demo (`sonoservo launch` on the
# installed bringup/sim.launch.yaml, its container a child process of the installed executable) on
# loopback DDS. Nothing of the source tree is read at run time: the script and the short scenario
# (tests/graph/scenarios/ellipsoid_fast.yaml, target reached in ~3 s) are copied into this folder
# of the build tree at configure time. Domain 225 (graph tests' base + 25: 200-224 are theirs),
# moved by SONOSERVO_TEST_DOMAIN_BASE like the others. Needs a complete build (what it installs).
if(TARGET sonoservo AND TARGET sonoservo_launch_components)
  configure_file(test_install.sh ${CMAKE_CURRENT_BINARY_DIR}/test_install.sh COPYONLY)
  configure_file(${PROJECT_SOURCE_DIR}/tests/graph/scenarios/ellipsoid_fast.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/ellipsoid_fast.yaml COPYONLY)
  find_program(SONOSERVO_BASH bash REQUIRED)
  add_test(NAME install.demo_from_prefix
           COMMAND ${SONOSERVO_BASH} ${CMAKE_CURRENT_BINARY_DIR}/test_install.sh ${CMAKE_COMMAND}
                   ${PROJECT_BINARY_DIR} ${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_LIBDIR} ${CMAKE_INSTALL_DATADIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/ellipsoid_fast.yaml
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # A real-time graph: never at the same time as another one (cmake/SonoservoSubdirs.cmake).
  set_tests_properties(install.demo_from_prefix PROPERTIES LABELS install RESOURCE_LOCK realtime_graph TIMEOUT 180
                       ENVIRONMENT_MODIFICATION "LD_LIBRARY_PATH=unset:")
endif()
