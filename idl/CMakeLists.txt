# Message types generated at BUILD time from the IDL files of this folder (nothing generated is
# committed). Two targets, one per vendor generator:
#   sonoservo_idl_fastdds  fastddsgen C++ classes + PubSubTypes: the project's ONE message type system
#                          (include <sonoservo/msgs/fastdds/<file>.h>)
#   sonoservo_idl_cyclone  idlc C descriptors, used only to create Cyclone topics whose payload is the
#                          fastcdr bytes of the C++ classes (include <sonoservo/msgs/cyclone/<file>.h>)
# fastddsgen runs without -typeobject: Fast's XTypes TypeInformation makes Cyclone 0.10 drop the
# endpoint (research dds-feasibility §1).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_program(SONOSERVO_FASTDDSGEN fastddsgen REQUIRED)
find_program(SONOSERVO_IDLC idlc HINTS /usr/bin REQUIRED)

set(SONOSERVO_IDL_NAMES builtin_interfaces std_msgs geometry_msgs sensor_msgs sonoservo_msgs)
set(SONOSERVO_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "IDL sources of the project")
set(generated_root ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(fast_dir ${generated_root}/sonoservo/msgs/fastdds)
set(cyclone_dir ${generated_root}/sonoservo/msgs/cyclone)

set(idl_files "")
set(fast_outputs "")
set(fast_sources "")
set(cyclone_outputs "")
set(cyclone_sources "")
foreach(name ${SONOSERVO_IDL_NAMES})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND fast_outputs ${fast_dir}/${name}.h ${fast_dir}/${name}.cxx
                           ${fast_dir}/${name}PubSubTypes.h ${fast_dir}/${name}PubSubTypes.cxx)
  list(APPEND fast_sources ${fast_dir}/${name}.cxx ${fast_dir}/${name}PubSubTypes.cxx)
  list(APPEND cyclone_outputs ${cyclone_dir}/${name}.h ${cyclone_dir}/${name}.c)
  list(APPEND cyclone_sources ${cyclone_dir}/${name}.c)
endforeach()

# -replace: without it fastddsgen silently keeps stale files (research §1).
add_custom_command(
  OUTPUT ${fast_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fast_dir}
  COMMAND ${SONOSERVO_FASTDDSGEN} -replace -d ${fast_dir} -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: C++ message classes from idl/"
  VERBATIM)

set(idlc_commands "")
foreach(name ${SONOSERVO_IDL_NAMES})
  list(APPEND idlc_commands COMMAND ${SONOSERVO_IDLC} -o ${cyclone_dir} -I ${CMAKE_CURRENT_SOURCE_DIR}
                            ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
endforeach()
add_custom_command(
  OUTPUT ${cyclone_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${cyclone_dir}
  ${idlc_commands}
  DEPENDS ${idl_files}
  COMMENT "idlc: Cyclone topic descriptors from idl/"
  VERBATIM)

add_library(sonoservo_idl_fastdds STATIC ${fast_sources})
# SYSTEM: the generated headers are not ours to lint, also where project code includes them (-Werror).
target_include_directories(sonoservo_idl_fastdds SYSTEM PUBLIC ${generated_root})
target_link_libraries(sonoservo_idl_fastdds PUBLIC fastrtps fastcdr)
# Generated code is not ours to lint.
target_compile_options(sonoservo_idl_fastdds PRIVATE -w)
set_target_properties(sonoservo_idl_fastdds PROPERTIES SONOSERVO_GENERATED_CODE ON)

add_library(sonoservo_idl_cyclone STATIC ${cyclone_sources})
target_include_directories(sonoservo_idl_cyclone SYSTEM PUBLIC ${generated_root})
target_link_libraries(sonoservo_idl_cyclone PUBLIC CycloneDDS::ddsc)
target_compile_options(sonoservo_idl_cyclone PRIVATE -w)
set_target_properties(sonoservo_idl_cyclone PROPERTIES SONOSERVO_GENERATED_CODE ON)

# ROS 2 .msg definitions of the same structs (recordings name and describe their types the way rosbag2
# does): generated from the IDL, never written by hand.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(ros2msg_source ${generated_root}/sonoservo/msgs/ros2/ros2_definitions.cpp)
add_custom_command(
  OUTPUT ${ros2msg_source}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_root}/sonoservo/msgs/ros2
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/idl_to_ros2msg.py ${ros2msg_source} ${idl_files}
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/idl_to_ros2msg.py
  COMMENT "idl_to_ros2msg: ROS 2 .msg definitions from idl/"
  VERBATIM)
add_library(sonoservo_idl_ros2msg STATIC ${ros2msg_source} src/ros2_schema_lookup.cpp)
target_include_directories(sonoservo_idl_ros2msg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
