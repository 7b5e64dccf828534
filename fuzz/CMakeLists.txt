# libFuzzer targets for every parser of outside input (docs/fuzzing.md). Built only with
# -DSONOSERVO_BUILD_FUZZERS=ON and clang, in their own tree (build-fuzz): the top-level
# CMakeLists then compiles every project library with -fsanitize=fuzzer-no-link,address,undefined
# (cmake/SonoservoFuzzing.cmake). `cmake --build build-fuzz --target fuzzers` builds only these
# executables and what they link.
add_custom_target(fuzzers)

# sonoservo_add_fuzzer(name SOURCES a.cpp LIBS lib...): fuzz_<name> in bin/, corpus in corpus/<name>/.
function(sonoservo_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(fuzzers fuzz_${name})
endfunction()

# Volumes: headers and data (raw, gzip) of both formats.
sonoservo_add_fuzzer(metaimage SOURCES fuzz_metaimage.cpp LIBS sonoservo_imaging)
sonoservo_add_fuzzer(nrrd SOURCES fuzz_nrrd.cpp LIBS sonoservo_imaging)
sonoservo_add_fuzzer(volume_data SOURCES fuzz_volume_data.cpp LIBS sonoservo_imaging)

# Contours: the CSV of `sonoservo features --contour`, and any polygon -> moments and features.
sonoservo_add_fuzzer(contour_csv SOURCES fuzz_contour_csv.cpp ${PROJECT_SOURCE_DIR}/tools/sonoservo/contour_csv.cpp
                     LIBS sonoservo_core)
target_include_directories(fuzz_contour_csv PRIVATE ${PROJECT_SOURCE_DIR}/tools/sonoservo)
sonoservo_add_fuzzer(contour_features SOURCES fuzz_contour_features.cpp LIBS sonoservo_core)

# Recordings: MCAP files through the streaming reader (chunks, compression, CRCs).
if(TARGET sonoservo_mcap)
  sonoservo_add_fuzzer(mcap_reader SOURCES fuzz_mcap_reader.cpp LIBS sonoservo_mcap)
endif()

# YAML: the project's parsers on top of yaml-cpp.
sonoservo_add_fuzzer(phantom_yaml SOURCES fuzz_phantom_yaml.cpp LIBS sonoservo_phantom yaml-cpp)
sonoservo_add_fuzzer(scenario_yaml SOURCES fuzz_scenario_yaml.cpp LIBS sonoservo_config yaml-cpp)
if(TARGET sonoservo_launch)
  sonoservo_add_fuzzer(launch_yaml SOURCES fuzz_launch_yaml.cpp LIBS sonoservo_launch yaml-cpp)
endif()

# CDR of every message a component receives, decoded as the runtime does, then the graph's
# conversions of it.
if(TARGET sonoservo_graph)
  foreach(message image image_geometry contour normal_field pose_stamped twist_stamped servo_target robot_state
                  servo_status servo_features wrench_stamped force_status)
    # The servo's own message conversion (control/src, compiled in: its library is a component).
    sonoservo_add_fuzzer(cdr_${message}
                         SOURCES fuzz_cdr_${message}.cpp ${PROJECT_SOURCE_DIR}/components/control/src/message_conversion.cpp
                         LIBS sonoservo_graph sonoservo_pipeline sonoservo_runtime sonoservo_core)
    target_include_directories(fuzz_cdr_${message} PRIVATE ${PROJECT_SOURCE_DIR}/components/control/src)
  endforeach()
  # Writes the CDR seed corpus (fuzz/corpus/cdr_*): valid samples of each message, serialised.
  add_executable(make_cdr_seeds make_cdr_seeds.cpp)
  target_link_libraries(make_cdr_seeds PRIVATE sonoservo_graph sonoservo_runtime)
  add_dependencies(fuzzers make_cdr_seeds)
endif()
