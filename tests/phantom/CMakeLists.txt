sonoservo_add_gtest(test_phantom
  SOURCES test_shapes.cpp test_phantom_yaml.cpp test_slicer_conic.cpp test_slicer_unions.cpp
          test_slicer_errors.cpp test_slicer_smoothness.cpp test_slicer_nonconvex.cpp
          test_slicer_random_unions.cpp test_slicer_corners.cpp
  LIBS sonoservo_phantom
  LABELS phantom)
