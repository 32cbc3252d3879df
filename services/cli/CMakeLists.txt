# The `rovercosim` executable: one file per sub-command, each thin (parse, validate, call the
# library that does the work). Built as build/services/rovercosim, the path the docs give.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(rovercosim
  main.cpp
  cmd_run.cpp
  cmd_wheel.cpp
  cmd_optimize_load.cpp
  cmd_sweep.cpp
  cmd_reproduce.cpp
  cmd_node.cpp
  cmd_monitor.cpp
  cmd_telemetry.cpp
  cmd_replay.cpp
)
set_target_properties(rovercosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/services)
target_compile_definitions(rovercosim PRIVATE ROVERCOSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(rovercosim PRIVATE
  rovercosim::study rovercosim::distributed rovercosim::runtime rovercosim::transport rovercosim::telemetry
  rovercosim::terrain rovercosim::controller rovercosim::messages
  nlohmann_json::nlohmann_json CLI11::CLI11 rovercosim_warnings)
install(TARGETS rovercosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
