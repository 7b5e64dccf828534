# sonoservo_bridge: `sonoservo bridge` (issue #14), a Foxglove WebSocket server (foxglove.websocket.v1)
# in front of the graph, and the live page it serves (web/, compiled into the library).
# websocketpp 0.8.2 (Debian) does not compile as C++20: its one source is a C++17 object library.
add_library(sonoservo_bridge_ws OBJECT src/websocket_server.cpp)
set_target_properties(sonoservo_bridge_ws PROPERTIES CXX_STANDARD 17)
target_include_directories(sonoservo_bridge_ws PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)

set(web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/live.js
              ${CMAKE_CURRENT_SOURCE_DIR}/web/cdr.js)
set(web_source ${CMAKE_CURRENT_BINARY_DIR}/web_files.cpp)
add_custom_command(
  OUTPUT ${web_source}
  COMMAND ${CMAKE_COMMAND} -DOUT=${web_source} "-DFILES=${web_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "bridge: embedding the live page"
  VERBATIM)

find_package(nlohmann_json REQUIRED)
add_library(sonoservo_bridge
  src/foxglove_protocol.cpp
  src/web_assets.cpp
  src/bridge.cpp
  ${web_source}
  $<TARGET_OBJECTS:sonoservo_bridge_ws>
)
target_include_directories(sonoservo_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_bridge PUBLIC sonoservo_runtime PRIVATE sonoservo_idl_ros2msg nlohmann_json::nlohmann_json
                                                                        Threads::Threads)
