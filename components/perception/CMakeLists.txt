# The perception side of the component graph: imaging, segmentation, estimation (see README.md).

# SHARED so that the SONOSERVO_REGISTER_COMPONENT registrations are kept (runtime README).
add_library(sonoservo_perception_components SHARED
  src/scenario_source.cpp
  src/imaging_component.cpp
  src/graph_probe.cpp
  src/segmentation_component.cpp
  src/estimation_component.cpp)
target_include_directories(sonoservo_perception_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_perception_components
  PUBLIC sonoservo_runtime sonoservo_core sonoservo_config sonoservo_imaging sonoservo_pipeline
         sonoservo_hardware_simulated
  PRIVATE sonoservo_graph sonoservo_estimation sonoservo_phantom)
# Nothing references a component library's symbols directly (components are created by name), so
# a linker with --as-needed would drop it: keep it on the link line of whoever links it.
target_link_options(sonoservo_perception_components INTERFACE "LINKER:--no-as-needed")
