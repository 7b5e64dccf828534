add_executable(bench_imaging bench_imaging.cpp)
target_link_libraries(bench_imaging PRIVATE sonoservo_probe_sim sonoservo_imaging benchmark::benchmark)
target_include_directories(bench_imaging PRIVATE ${PROJECT_SOURCE_DIR}/tests/imaging)
