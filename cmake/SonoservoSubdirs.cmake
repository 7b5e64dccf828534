# Lets areas of the tree be added independently: a folder joins the build when it has a CMakeLists.
# SONOSERVO_SKIP_DIRS (cache, ;-list of folders relative to the top) leaves folders out, which
# lets one area be built while another is being rewritten.
set(SONOSERVO_SKIP_DIRS "" CACHE STRING "Folders (relative to the source top) to leave out of the build")
function(sonoservo_add_subdirectory_if_present dir)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  if(rel IN_LIST SONOSERVO_SKIP_DIRS)
    return()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endfunction()

# Adds every immediate sub-folder of the current folder that has a CMakeLists.txt.
function(sonoservo_add_all_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    sonoservo_add_subdirectory_if_present(${child})
  endforeach()
endfunction()

# sonoservo_add_gtest(name SOURCES a.cpp b.cpp LIBS lib1 lib2): one GoogleTest executable in bin/, registered with CTest.
# Tests labelled e2e or netns run whole DDS graphs in real time and assert timing (frames, rates,
# watchdog delays): they share the CTest resource lock "realtime_graph", so `ctest -j2` never runs
# two of them at once on a 2-core machine (two graphs at once starve each other's 500 Hz threads).
function(sonoservo_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  set(extra_properties "")
  if("e2e" IN_LIST T_LABELS OR "netns" IN_LIST T_LABELS)
    set(extra_properties RESOURCE_LOCK realtime_graph)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}" ${extra_properties})
endfunction()
