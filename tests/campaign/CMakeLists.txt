# Campaigns (issue #16): many seeded runs of a scenario in the simulated loop.
if(TARGET sonoservo_campaign AND TARGET sonoservo_estimation_sim AND TARGET sonoservo_imaging_sim)
  find_package(nlohmann_json REQUIRED)
  sonoservo_add_gtest(test_campaign SOURCES test_campaign.cpp
                      LIBS sonoservo_campaign sonoservo_config sonoservo_estimation_sim sonoservo_imaging_sim nlohmann_json::nlohmann_json
                      LABELS campaign)
  target_compile_definitions(test_campaign PRIVATE SONOSERVO_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/graph/scenarios"
                                               SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
