# The simulator's optional modes (model-free normals, rendered B-mode images) end to end.
if(TARGET sonoservo_estimation_sim AND TARGET sonoservo_imaging_sim)
  sonoservo_add_gtest(test_sim_modes SOURCES test_sim_modes.cpp
    LIBS sonoservo_estimation_sim sonoservo_imaging_sim LABELS servo)
  target_compile_definitions(test_sim_modes PRIVATE SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Imaging sources in the simulator (volumes, binary images, captured s*, frames, bad input through
# `sonoservo sim`) and the thesis 5.3 / 5.4 reproductions on images.
if(TARGET sonoservo_estimation_sim AND TARGET sonoservo_imaging_sim)
  find_package(nlohmann_json REQUIRED)
  sonoservo_add_gtest(test_sim_imaging SOURCES test_sim_imaging.cpp test_imaging_reproductions.cpp test_two_sections.cpp
    LIBS sonoservo_estimation_sim sonoservo_imaging_sim nlohmann_json::nlohmann_json LABELS imaging)
  add_dependencies(test_sim_imaging sonoservo)
  target_compile_definitions(test_sim_imaging PRIVATE SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      SONOSERVO_BIN="$<TARGET_FILE:sonoservo>")
endif()

# Six-feature model-free runs on asymmetric unions (issue #3): pose recovered after the open loop.
if(TARGET sonoservo_estimation_sim)
  sonoservo_add_gtest(test_model_free_unions SOURCES test_model_free_unions.cpp
    LIBS sonoservo_estimation_sim LABELS servo)
  target_compile_definitions(test_model_free_unions PRIVATE SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# A wrong hand-eye estimate: how F1 degrades (docs/results.md, "Hand-eye error").
if(TARGET sonoservo_estimation_sim)
  sonoservo_add_gtest(test_hand_eye SOURCES test_hand_eye.cpp LIBS sonoservo_estimation_sim LABELS servo)
  target_compile_definitions(test_hand_eye PRIVATE SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Diagnosis tool (not a test): success rates of six-feature model-free runs on random asymmetric
# unions (issue #3). bin/model_free_union_batch --cases N --seed S --methods model,curved_line
if(TARGET sonoservo_estimation_sim)
  find_package(nlohmann_json REQUIRED)
  add_executable(model_free_union_batch model_free_union_batch.cpp)
  target_link_libraries(model_free_union_batch PRIVATE sonoservo_estimation_sim nlohmann_json::nlohmann_json)
endif()

# The thesis's studies that are not one scenario each (issue #16): its contour noise model beside
# the project's, the feature-set rankings B1-B6, the estimator sweeps, and the fold remedies on a
# random union (docs/results.md).
if(TARGET sonoservo_estimation_sim AND TARGET sonoservo_imaging_sim)
  sonoservo_add_gtest(test_thesis_studies SOURCES test_noise_model.cpp test_feature_rankings.cpp test_estimator_sweeps.cpp test_fold_remedies.cpp
    LIBS sonoservo_estimation_sim sonoservo_imaging_sim LABELS servo)
  target_compile_definitions(test_thesis_studies PRIVATE SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
