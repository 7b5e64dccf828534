# -DSONOSERVO_BUILD_FUZZERS=ON: every project target is compiled for libFuzzer with ASan + UBSan
# (coverage without libFuzzer's main; the fuzz/ executables add -fsanitize=fuzzer). Clang only.
option(SONOSERVO_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang; use a separate build tree)" OFF)
if(SONOSERVO_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SONOSERVO_BUILD_FUZZERS needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Every UBSan finding stops the run (a fuzzer must crash on it, not print and go on).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
