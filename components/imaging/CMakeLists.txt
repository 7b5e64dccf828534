# sonoservo_imaging: DDS-free imaging (issue 5): volumes and their file formats, reslicing, the
# B-mode image model, segmentation (binary contours, polar snake) and contour pictures.
find_package(ZLIB REQUIRED)

add_library(sonoservo_imaging
  src/image_checks.cpp
  src/volume.cpp
  src/voxel_codec.cpp
  src/metaimage.cpp
  src/nrrd.cpp
  src/volume_io.cpp
  src/reslice.cpp
  src/object_field.cpp
  src/section_mask.cpp
  src/anti_aliased_section.cpp
  src/scatterer_field.cpp
  src/bmode_model.cpp
  src/volume_generators.cpp
  src/fourier_contour.cpp
  src/polar_resampling.cpp
  src/arc_length_resampling.cpp
  src/binary_segmentation.cpp
  src/polar_snake.cpp
  src/contour_overlay.cpp
)
target_include_directories(sonoservo_imaging PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_imaging
  PUBLIC sonoservo_core Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs ZLIB::ZLIB)
target_include_directories(sonoservo_imaging SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# Phantoms are one possible object source; the adapter joins when the phantom library exists.
if(TARGET sonoservo_phantom)
  target_sources(sonoservo_imaging PRIVATE src/phantom_field.cpp)
  target_link_libraries(sonoservo_imaging PUBLIC sonoservo_phantom)
  target_compile_definitions(sonoservo_imaging PUBLIC SONOSERVO_IMAGING_HAS_PHANTOM=1)
endif()
