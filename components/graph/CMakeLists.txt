# sonoservo_graph: core types <-> the graph's message classes (Pose, Twist, Contour, stamps) and
# the header conventions every graph component shares (frame sequence in frame_id, stamp ages).
add_library(sonoservo_graph STATIC src/message_conversions.cpp)
target_include_directories(sonoservo_graph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_graph PUBLIC sonoservo_runtime sonoservo_core)
