cmake_minimum_required(VERSION 3.25)
project(sonoservo VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the servo loop and the benchmarks are only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SONOSERVO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SONOSERVO_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(SONOSERVO_WITH_DDS "Build the DDS component graph (Fast DDS + Cyclone DDS)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)

add_compile_options(-Wall -Wextra -Wpedantic)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(cmake/SonoservoSubdirs.cmake)
include(cmake/SonoservoFuzzing.cmake)
include(cmake/SonoservoTargetFlags.cmake)
include(cmake/SonoservoInstall.cmake)

# The DDS-free core first, then what builds on it. Each folder owns its CMakeLists.
sonoservo_add_subdirectory_if_present(components/core)
sonoservo_add_subdirectory_if_present(components/estimation)
sonoservo_add_subdirectory_if_present(components/phantom)
sonoservo_add_subdirectory_if_present(components/imaging)
sonoservo_add_subdirectory_if_present(components/config)
sonoservo_add_subdirectory_if_present(hardware)
sonoservo_add_subdirectory_if_present(components/pipeline)
sonoservo_add_subdirectory_if_present(components/results)
sonoservo_add_subdirectory_if_present(components/mcap)
sonoservo_add_subdirectory_if_present(components/sim)
sonoservo_add_subdirectory_if_present(components/campaign)
if(SONOSERVO_WITH_DDS)
  sonoservo_add_subdirectory_if_present(idl)
  sonoservo_add_subdirectory_if_present(components/runtime)
  sonoservo_add_subdirectory_if_present(components/graph)
  # The graph's components: thin wrappers moving data between DDS and the core above.
  sonoservo_add_subdirectory_if_present(components/perception)
  sonoservo_add_subdirectory_if_present(components/robot)
  sonoservo_add_subdirectory_if_present(components/control)
  sonoservo_add_subdirectory_if_present(components/launch)
  # Recording and replay of the graph's topics (MCAP files, ros2 layout).
  sonoservo_add_subdirectory_if_present(components/recording)
  # Live views: a Foxglove WebSocket bridge and the live page.
  sonoservo_add_subdirectory_if_present(components/bridge)
else()
  # Without DDS only the DDS-free cores (guarded there), e.g. for the ASan tree.
  sonoservo_add_subdirectory_if_present(components/robot)
  sonoservo_add_subdirectory_if_present(components/control)
endif()
sonoservo_add_subdirectory_if_present(tools)

if(SONOSERVO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  sonoservo_add_subdirectory_if_present(tests)
endif()
if(SONOSERVO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  sonoservo_add_subdirectory_if_present(bench)
endif()

# -Werror and sanitizers (SONOSERVO_WERROR, SONOSERVO_SANITIZE) on every target defined above.
sonoservo_apply_target_flags()

# libFuzzer targets (docs/fuzzing.md): only with -DSONOSERVO_BUILD_FUZZERS=ON, in their own tree.
if(SONOSERVO_BUILD_FUZZERS)
  sonoservo_add_subdirectory_if_present(fuzz)
endif()

# `cmake --install`: bin/sonoservo, lib/ (component libraries), share/sonoservo/{bringup,idl}.
sonoservo_install()
