# DDS tests: every test runs on loopback with its own domain id (see dds_test_support.hpp), with
# bounded waits sized for a loaded 2-core machine.
sonoservo_add_gtest(test_dds_transport
  SOURCES test_message_types.cpp test_transport_pubsub.cpp test_transport_qos.cpp test_loopback_sockets.cpp test_transport_errors.cpp
  LIBS sonoservo_runtime
  LABELS dds)
sonoservo_add_gtest(test_dds_runtime
  SOURCES test_parameters.cpp test_executor.cpp test_components.cpp test_topic_tools.cpp test_fault_injection.cpp test_logger.cpp
  LIBS sonoservo_runtime
  LABELS dds)

# Each case re-executes the binary (malloc settings are process-wide).
sonoservo_add_gtest(test_steady_allocator
  SOURCES test_steady_allocator.cpp
  LIBS sonoservo_runtime
  LABELS dds)

# Interop with the plain vendor programs of tools/interop (separate processes, no shared code).
if(TARGET interop_cyclone_echo AND TARGET interop_fastdds_echo)
  sonoservo_add_gtest(test_dds_interop
    SOURCES test_interop.cpp
    LIBS sonoservo_runtime
    LABELS dds)
  target_compile_definitions(test_dds_interop PRIVATE
    SONOSERVO_INTEROP_CYCLONE_ECHO="$<TARGET_FILE:interop_cyclone_echo>"
    SONOSERVO_INTEROP_FASTDDS_ECHO="$<TARGET_FILE:interop_fastdds_echo>"
    SONOSERVO_BRINGUP_DDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../bringup/dds")
  add_dependencies(test_dds_interop interop_cyclone_echo interop_fastdds_echo)
endif()

# Liveliness: a separate writer process, SIGKILLed by the test.
add_executable(dds_test_command_writer dds_test_command_writer.cpp)
target_link_libraries(dds_test_command_writer PRIVATE sonoservo_runtime)
sonoservo_add_gtest(test_dds_liveliness
  SOURCES test_liveliness.cpp
  LIBS sonoservo_runtime
  LABELS dds)
target_compile_definitions(test_dds_liveliness PRIVATE SONOSERVO_COMMAND_WRITER="$<TARGET_FILE:dds_test_command_writer>")
add_dependencies(test_dds_liveliness dds_test_command_writer)
