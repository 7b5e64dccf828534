# Plain vendor programs for the interop tests: each is generated from idl/ by its vendor's own
# generator and shares no code with the project (neither sonoservo_idl_* nor sonoservo_runtime).
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_program(INTEROP_FASTDDSGEN fastddsgen REQUIRED)

set(idl_dir ${CMAKE_SOURCE_DIR}/idl)
if(DEFINED SONOSERVO_IDL_DIR)
  set(idl_dir ${SONOSERVO_IDL_DIR})
endif()
set(interop_idls builtin_interfaces std_msgs geometry_msgs sensor_msgs sonoservo_msgs)

# Cyclone: idlc through CycloneDDS's own CMake function.
set(cyclone_idl_files "")
foreach(name ${interop_idls})
  list(APPEND cyclone_idl_files ${idl_dir}/${name}.idl)
endforeach()
idlc_generate(TARGET interop_cyclone_types FILES ${cyclone_idl_files} INCLUDES ${idl_dir})
# Generated code is not ours to lint (-Werror, cmake/SonoservoTargetFlags.cmake): idlc's sources are
# compiled into the programs below, its headers included by them.
get_target_property(cyclone_generated interop_cyclone_types INTERFACE_SOURCES)
set_source_files_properties(${cyclone_generated} PROPERTIES COMPILE_OPTIONS -w)
get_target_property(cyclone_generated_dirs interop_cyclone_types INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET interop_cyclone_types APPEND PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${cyclone_generated_dirs})
add_executable(interop_cyclone_echo interop_cyclone_echo.c)
target_link_libraries(interop_cyclone_echo PRIVATE interop_cyclone_types CycloneDDS::ddsc)
add_executable(interop_cyclone_graph interop_cyclone_graph.c)
target_link_libraries(interop_cyclone_graph PRIVATE interop_cyclone_types CycloneDDS::ddsc)

# Fast DDS: fastddsgen into a private directory.
set(fast_gen ${CMAKE_CURRENT_BINARY_DIR}/fastdds_gen)
set(fast_outputs "")
set(fast_idl_files "")
foreach(name ${interop_idls})
  list(APPEND fast_idl_files ${idl_dir}/${name}.idl)
  list(APPEND fast_outputs ${fast_gen}/${name}.cxx ${fast_gen}/${name}PubSubTypes.cxx)
endforeach()
add_custom_command(
  OUTPUT ${fast_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fast_gen}
  COMMAND ${INTEROP_FASTDDSGEN} -replace -d ${fast_gen} -I ${idl_dir} ${fast_idl_files}
  DEPENDS ${fast_idl_files}
  COMMENT "fastddsgen: types for the plain Fast DDS interop program"
  VERBATIM)
add_library(interop_fastdds_types STATIC ${fast_outputs})
# SYSTEM and SONOSERVO_GENERATED_CODE: generated code is exempt from -Werror (cmake/SonoservoTargetFlags.cmake).
target_include_directories(interop_fastdds_types SYSTEM PUBLIC ${fast_gen})
set_target_properties(interop_fastdds_types PROPERTIES SONOSERVO_GENERATED_CODE ON)
target_link_libraries(interop_fastdds_types PUBLIC fastrtps fastcdr)
add_executable(interop_fastdds_echo interop_fastdds_echo.cpp)
target_link_libraries(interop_fastdds_echo PRIVATE interop_fastdds_types)
add_executable(interop_fastdds_graph interop_fastdds_graph.cpp)
target_link_libraries(interop_fastdds_graph PRIVATE interop_fastdds_types)
set_source_files_properties(${fast_outputs} PROPERTIES COMPILE_OPTIONS -w)
