add_executable(bench_slicer bench_slicer.cpp)
target_link_libraries(bench_slicer PRIVATE sonoservo_phantom benchmark::benchmark benchmark::benchmark_main)
