# sonoservo_hardware_simulated: simulated devices behind the hardware interfaces: imagers (binary,
# B-mode, volume: an image for a pose), the simulated probe driver over an imager and a pose
# source, the simulated robot; the body it touches (contact model, acoustic coupling) and the
# force/torque sensor.
add_library(sonoservo_hardware_simulated
  src/binary_imager.cpp
  src/bmode_imager.cpp
  src/volume_imager.cpp
  src/simulated_probe.cpp
  src/world_imager.cpp
  src/simulated_robot.cpp
  src/contact_model.cpp
  src/coupled_imager.cpp
  src/moving_object_imager.cpp
  src/force_sensor.cpp)
target_include_directories(sonoservo_hardware_simulated PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_hardware_simulated PUBLIC sonoservo_hardware sonoservo_imaging sonoservo_core sonoservo_config opencv_core
                                                   PRIVATE opencv_imgproc)
