# The tree stays formatted as .clang-format says (tools/format.sh applies it).
find_program(SONOSERVO_CLANG_FORMAT NAMES clang-format clang-format-14)
if(SONOSERVO_CLANG_FORMAT)
  add_test(NAME clang_format_clean COMMAND ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
  set_tests_properties(clang_format_clean PROPERTIES LABELS style ENVIRONMENT "CLANG_FORMAT=${SONOSERVO_CLANG_FORMAT}")
else()
  message(WARNING "clang-format not found: the test clang_format_clean is not registered")
endif()
