# Live view: the Foxglove WebSocket server (foxglove.websocket.v1) a run streams its telemetry
# and 3D scene to (`run --live`, `node --role logger --live`). websocketpp (header-only, Debian
# libwebsocketpp-dev) on standalone asio (libasio-dev) does the WebSocket framing.
find_package(nlohmann_json 3 REQUIRED)
find_path(ROVERCOSIM_WEBSOCKETPP_INCLUDE websocketpp/server.hpp REQUIRED)
find_path(ROVERCOSIM_ASIO_INCLUDE asio.hpp REQUIRED)
rovercosim_library(live
  SOURCES src/live_server.cpp src/ws_endpoint.cpp
  PUBLIC rovercosim::telemetry
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(rovercosim_live SYSTEM PRIVATE ${ROVERCOSIM_WEBSOCKETPP_INCLUDE} ${ROVERCOSIM_ASIO_INCLUDE})
# websocketpp 0.8 does not compile as C++20 (template-ids on constructors and destructors):
# ws_endpoint.cpp alone is C++17; its header has plain C++ types only.
set_source_files_properties(src/ws_endpoint.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
