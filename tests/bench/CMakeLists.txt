# The benchmark and fuzzing tables of docs/ must be what the committed JSON in bench/results/ says
# (tools/bench_tables.py regenerates them; bench/run-benchmarks.sh measures).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_tables_match_results
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/bench_tables.py --check docs/benchmarks.md docs/fuzzing.md docs/recording.md docs/results.md)
  set_tests_properties(bench_tables_match_results PROPERTIES LABELS bench)
endif()
