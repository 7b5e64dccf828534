if(TARGET sonoservo_recording)
  add_executable(bench_record_soak bench_record_soak.cpp)
  target_link_libraries(bench_record_soak PRIVATE sonoservo_mcap sonoservo_runtime CLI11::CLI11)
endif()
