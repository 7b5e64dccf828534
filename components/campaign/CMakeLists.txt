# sonoservo_campaign: `sonoservo campaign FILE` (issue #16): many runs of one scenario in the
# simulated loop from seeded random starts, resumable, in parallel; table, summary, figure. DDS-free.
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
add_library(sonoservo_campaign src/campaign_spec.cpp src/campaign_run.cpp src/campaign_plot.cpp)
target_include_directories(sonoservo_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_campaign PUBLIC sonoservo_core PRIVATE sonoservo_sim sonoservo_config yaml-cpp
                                                                   nlohmann_json::nlohmann_json PkgConfig::PLPLOT Threads::Threads)
