# sonoservo_results: the results of a servo run, whichever driver ran it (the simulated loop or the
# graph's mission), and what is written from them: summary.json, trace.csv, the PNG figures.
find_package(nlohmann_json REQUIRED)
add_library(sonoservo_results src/result_files.cpp src/plots.cpp)
target_include_directories(sonoservo_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_results PUBLIC sonoservo_core sonoservo_pipeline
                                        PRIVATE nlohmann_json::nlohmann_json PkgConfig::PLPLOT)
