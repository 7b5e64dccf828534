# The simulator's optional modes (model-free normals, rendered B-mode images) end to end.
if(TARGET sonoservo_estimation_sim AND TARGET sonoservo_imaging_sim)
  sonoservo_add_gtest(test_sim_modes SOURCES test_sim_modes.cpp
    LIBS sonoservo_estimation_sim sonoservo_imaging_sim LABELS servo)
  target_compile_definitions(test_sim_modes PRIVATE SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
