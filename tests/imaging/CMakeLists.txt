# Imaging tests (issue 5): volumes and formats, reslicing, probes, segmentation accuracy, pictures.
sonoservo_add_gtest(test_imaging
  SOURCES
    test_volume_io.cpp
    test_volume_bounds.cpp
    test_reslice.cpp
    test_fourier_contour.cpp
    test_binary_segmentation.cpp
    test_anti_aliased_section.cpp
    test_bmode_probe.cpp
    test_polar_snake.cpp
    test_segmentation_accuracy.cpp
    test_overlay.cpp
    test_volume_generators.cpp
    test_phantom_field.cpp
  LIBS sonoservo_hardware_simulated sonoservo_imaging opencv_imgcodecs z
  LABELS imaging)
