add_executable(bench_core bench_features.cpp)
target_link_libraries(bench_core PRIVATE sonoservo_core benchmark::benchmark benchmark::benchmark_main)
# The comparison with ViSP's vpMomentObject is a separate executable so the GPL library stays out
# of everything but this measurement.
find_package(ViSPCore)
if(ViSPCore_FOUND)
  add_executable(bench_visp_moments bench_visp_moments.cpp)
  target_link_libraries(bench_visp_moments PRIVATE sonoservo_core ViSP::core benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(bench_visp_moments PROPERTIES CXX_STANDARD 17)  # ViSP 3.5 headers are not C++20
endif()
