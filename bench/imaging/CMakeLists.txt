add_executable(bench_imaging bench_imaging.cpp)
target_link_libraries(bench_imaging PRIVATE sonoservo_hardware_simulated sonoservo_imaging benchmark::benchmark)
target_include_directories(bench_imaging PRIVATE ${PROJECT_SOURCE_DIR}/tests/imaging)
if(TARGET sonoservo_steady_allocator)  # as in the processes that render and segment every frame
  target_link_libraries(bench_imaging PRIVATE sonoservo_steady_allocator)
  target_compile_definitions(bench_imaging PRIVATE HAVE_SONOSERVO_STEADY_ALLOCATOR=1)
endif()
