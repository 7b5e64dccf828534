# The DDS-free servo pipeline both drivers run: the state machine against the simulated loop,
# targets, excitation (with the estimators' warm-up), holds, bad frames and fault counting; the
# command shaper; the model-free normal stage; the stamp-keyed pose cache; and the same frames fed
# to the simulated driver and to the one-process graph (test_pipeline_graph, DDS).
if(TARGET sonoservo_pipeline AND TARGET sonoservo_sim)
  sonoservo_add_gtest(test_pipeline SOURCES test_servo_pipeline.cpp test_pose_cache.cpp test_section_normals.cpp
                           test_frame_assembler.cpp test_image_segmenter.cpp
                      LIBS sonoservo_pipeline sonoservo_sim LABELS pipeline)
  target_compile_definitions(test_pipeline PRIVATE SONOSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/bringup/scenarios")
endif()
if(TARGET sonoservo_perception_components AND TARGET sonoservo_control_components)
  # DDS domain offsets 68 and 69 (graphDomain(18), graphDomain(19)).
  sonoservo_add_gtest(test_pipeline_graph SOURCES test_pipeline_graph.cpp
                      LIBS sonoservo_perception_components sonoservo_control_components sonoservo_estimation_sim
                           sonoservo_graph LABELS "pipeline;dds")
  target_compile_definitions(test_pipeline_graph PRIVATE SONOSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/bringup/scenarios")
  target_link_options(test_pipeline_graph PRIVATE "LINKER:--no-as-needed")
endif()
