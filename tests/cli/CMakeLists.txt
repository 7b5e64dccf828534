# The public command-line interface end to end: runs build/bin/sonoservo as a user would.
find_package(nlohmann_json REQUIRED)
sonoservo_add_gtest(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(test_cli sonoservo)
target_compile_definitions(test_cli PRIVATE SONOSERVO_BIN="$<TARGET_FILE:sonoservo>"
                                            SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
