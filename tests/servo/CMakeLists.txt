# Tests of the core against re-sliced phantoms (finite differences, closed forms) and of the
# simulated servo loop and its scenario files.
sonoservo_add_gtest(test_servo
  SOURCES test_interaction_finite_differences.cpp test_cylinder_closed_form.cpp test_scenario_files.cpp test_servo_loop.cpp
    test_six_feature_folds.cpp test_contact_servo.cpp test_moving_object.cpp
  LIBS sonoservo_sim sonoservo_phantom sonoservo_core
  LABELS servo)
target_compile_definitions(test_servo PRIVATE SONOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
