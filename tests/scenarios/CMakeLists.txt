# Every shipped scenario (bringup/scenarios/*.yaml) run through `sonoservo sim` as a user runs it,
# with its key figures (iterations, final errors, recovered pose) asserted against the values
# docs/results.md states (expectations in scenario_expectations.cpp, one CTest entry per file).
# Labels: scenarios, plus long for runs over ~30 s on the 2-core VM (cost in scenario_expectations.cpp).
if(TARGET sonoservo)
  find_package(nlohmann_json REQUIRED)
  add_executable(test_scenarios test_scenarios.cpp scenario_expectations.cpp)
  target_link_libraries(test_scenarios PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_scenarios PRIVATE SONOSERVO_BIN="$<TARGET_FILE:sonoservo>"
                                                    SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_scenarios sonoservo)

  # The long runs (label long): wall time of `sonoservo sim` in the Release tree, 2026-12-16, two
  # runs at once on the 2-core VM under load ~8: union_curved_line_6features 34 s,
  # union_straight_line_6features 33 s, egg_curved_line_two_targets 33 s, egg_straight 23 s,
  # binary_curved_line_6features 19 s, union_two_lobes_curved_line 16 s; the other 16 scenarios
  # 1.8-12.5 s each (67 s together). All 22: about 225 s of run time, under 2.5 min with ctest -j2.
  # Added 2026-12-24 (issue #16, unloaded VM): kidney_x3_two_targets 38 s, ball_x1 21 s, two_sections_x5_tray 20 s,
  # egg_quadric_two_targets 10 s, union_quadric_6features 6.5 s, the other 16 new ones 0.5-2.4 s.
  # `ctest -LE long` leaves the long ones out; the test command runs them all.
  set(long_scenarios binary_curved_line_6features egg_curved_line_two_targets egg_straight_line_two_targets
                     union_curved_line_6features union_straight_line_6features union_two_lobes_curved_line
                     kidney_x3_two_targets ball_x1 two_sections_x5_tray)
  file(GLOB shipped RELATIVE ${PROJECT_SOURCE_DIR}/bringup/scenarios ${PROJECT_SOURCE_DIR}/bringup/scenarios/*.yaml)
  list(SORT shipped)
  foreach(file ${shipped})
    get_filename_component(name ${file} NAME_WE)
    string(REPLACE "-" "_" test_name ${name})  # as the test's parameter name
    add_test(NAME scenario.${name} COMMAND test_scenarios --gtest_filter=Shipped/ScenarioRun.ReproducesItsFigures/${test_name})
    set(labels scenarios)
    set(timeout 300)
    if(name IN_LIST long_scenarios)
      list(APPEND labels long)
      set(timeout 900)
    endif()
    set_tests_properties(scenario.${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
  endforeach()
  # A new scenario file without an expectation (or an expectation without a file) fails here.
  add_test(NAME scenario.every_file_has_expectations COMMAND test_scenarios --gtest_filter=ShippedScenarios.*)
  set_tests_properties(scenario.every_file_has_expectations PROPERTIES LABELS scenarios)
endif()
