# Every test folder. tests/support holds what the areas share (sonoservo/test/test_domain.hpp).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
sonoservo_add_all_subdirectories()
