sonoservo_add_gtest(test_core
  SOURCES test_pose.cpp test_moments.cpp test_features.cpp test_sphere_closed_form.cpp test_control_law.cpp test_contour.cpp test_pose_observability.cpp test_force_loop.cpp
    test_object_motion.cpp test_motion_compensation.cpp
  LIBS sonoservo_core
  LABELS core)
