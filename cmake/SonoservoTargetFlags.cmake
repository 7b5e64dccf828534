# Warnings-as-errors and sanitizers for the project's own targets (see docs/sanitizers.md).
#
# SONOSERVO_WERROR (ON): -Werror on every target the project compiles from its own sources, with gcc
#   (the compiler of the test command; the clang fuzz tree, build-fuzz, keeps warnings as warnings).
#   Targets compiled from generated code (fastddsgen, idlc) carry the property
#   SONOSERVO_GENERATED_CODE and are exempt; third-party headers come in as -isystem (imported
#   targets, SYSTEM include dirs).
# SONOSERVO_SANITIZE ("", "address,undefined" or "thread"): compiles and links every target the
#   project builds with -fsanitize=<value>, failing on the first report (-fno-sanitize-recover=all).
#   Nothing is added to CMAKE_<LANG>_FLAGS, so find_package/try_compile checks stay unsanitized.
option(SONOSERVO_WERROR "Treat compiler warnings in project code as errors" ON)
set(SONOSERVO_SANITIZE "" CACHE STRING "Sanitizers for project targets: empty, address,undefined or thread")
set_property(CACHE SONOSERVO_SANITIZE PROPERTY STRINGS "" "address,undefined" "thread")
if(SONOSERVO_SANITIZE AND NOT SONOSERVO_SANITIZE MATCHES "^(address|undefined|address,undefined|undefined,address|thread)$")
  message(FATAL_ERROR "SONOSERVO_SANITIZE=${SONOSERVO_SANITIZE}: expected address,undefined or thread")
endif()

# Every target defined in dir and its sub-directories (CMake has no global list of targets).
function(sonoservo_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    sonoservo_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# Called once, at the end of the top-level CMakeLists, when every target exists.
function(sonoservo_apply_target_flags)
  sonoservo_collect_targets(${PROJECT_SOURCE_DIR} targets)
  set(sanitize_options "")
  if(SONOSERVO_SANITIZE)
    # Frame pointers: ASan/TSan's fast unwinder gives whole stacks; recover=all: a finding fails the test.
    set(sanitize_options -fsanitize=${SONOSERVO_SANITIZE} -fno-omit-frame-pointer)
    if(NOT SONOSERVO_SANITIZE STREQUAL "thread")
      list(APPEND sanitize_options -fno-sanitize-recover=all)
    endif()
  endif()
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    if(sanitize_options)
      target_compile_options(${target} PRIVATE ${sanitize_options})
      if(NOT type MATCHES "^(STATIC_LIBRARY|OBJECT_LIBRARY)$")
        target_link_options(${target} PRIVATE ${sanitize_options})
      endif()
      # TSan: make the locks libstdc++ takes with pthread_mutex_clocklock visible (see the file).
      if(SONOSERVO_SANITIZE STREQUAL "thread" AND type STREQUAL "EXECUTABLE")
        target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizers/tsan_clocklock.c)
      endif()
    endif()
    get_target_property(generated ${target} SONOSERVO_GENERATED_CODE)
    if(SONOSERVO_WERROR AND NOT generated AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endforeach()
endfunction()
