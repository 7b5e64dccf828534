# sonoservo_hardware: the device interfaces (lifecycle, ProbeDriver, RobotDriver). DDS-free and
# simulation-free: what a driver for a real scanner or arm implements.
add_library(sonoservo_hardware src/device.cpp src/robot_driver.cpp)
target_include_directories(sonoservo_hardware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_hardware PUBLIC sonoservo_core opencv_core)
