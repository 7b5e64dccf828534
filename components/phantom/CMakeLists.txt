# sonoservo_phantom: analytic phantoms (implicit shapes, YAML format) and their sections by the
# probe plane (METHOD 7).
set(phantom_sources
  src/shape_checks.cpp
  src/sphere.cpp
  src/ellipsoid.cpp
  src/cylinder.cpp
  src/phantom.cpp
  src/phantom_yaml.cpp
  src/conic_section.cpp
  src/plane_restriction.cpp
  src/corners.cpp
  src/polar_slicer.cpp
  src/grid_slicer.cpp
  src/slicer.cpp
)

add_library(sonoservo_phantom ${phantom_sources})
target_include_directories(sonoservo_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# OpenCV (imgproc) only traces the fallback grid outlines; it stays out of the public interface.
target_link_libraries(sonoservo_phantom PUBLIC sonoservo_core Eigen3::Eigen yaml-cpp
                                        PRIVATE opencv_core opencv_imgproc)
