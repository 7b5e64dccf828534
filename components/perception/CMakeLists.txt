# The perception side of the component graph: imaging, segmentation, estimation (see README.md),
# plus the message conversions every graph component shares.

# Core types <-> message classes, stamps and the frame-sequence convention.
add_library(sonoservo_message_conversions STATIC conversions/src/message_conversions.cpp)
target_include_directories(sonoservo_message_conversions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/conversions/include)
target_link_libraries(sonoservo_message_conversions PUBLIC sonoservo_runtime sonoservo_core)

# SHARED so that the SONOSERVO_REGISTER_COMPONENT registrations are kept (runtime README).
add_library(sonoservo_perception_components SHARED
  src/scenario_source.cpp
  src/imaging_component.cpp
  src/graph_probe.cpp
  src/image_segmenter.cpp
  src/segmentation_component.cpp
  src/estimation_component.cpp)
target_include_directories(sonoservo_perception_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The simulator's scenario probe factory (imaging_settings.hpp) lives with the sim imaging modes.
target_include_directories(sonoservo_perception_components PRIVATE ${PROJECT_SOURCE_DIR}/components/sim/modes/src)
target_link_libraries(sonoservo_perception_components
  PUBLIC sonoservo_runtime sonoservo_core sonoservo_imaging sonoservo_hardware_simulated sonoservo_sim
  PRIVATE sonoservo_message_conversions sonoservo_imaging_sim sonoservo_estimation_sim
          sonoservo_estimation sonoservo_phantom)
# Nothing references a component library's symbols directly (components are created by name), so
# a linker with --as-needed would drop it: keep it on the link line of whoever links it.
target_link_options(sonoservo_perception_components INTERFACE "LINKER:--no-as-needed")
