# sonoservo_robot_sim: the RobotDriver interface and the simulated robot (DDS-free).
add_library(sonoservo_robot_sim src/simulated_robot.cpp)
target_include_directories(sonoservo_robot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_robot_sim PUBLIC sonoservo_core)
