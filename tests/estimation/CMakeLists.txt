sonoservo_add_gtest(test_estimation
  SOURCES test_ellipsoid.cpp test_primitives.cpp test_least_squares.cpp test_resampling.cpp test_health.cpp test_normal_repair.cpp
    test_update_gate.cpp
  LIBS sonoservo_estimation
  LABELS estimation)
