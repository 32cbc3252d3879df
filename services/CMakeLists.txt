# Co-simulation runtime: transport interface and backends, step protocol, runner, scenario
# loading, and the `rovercosim` command line.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(rovercosim_services_core
  src/qos.cpp
  src/json_schema.cpp
  src/soil_loader.cpp
)
add_library(rovercosim::services_core ALIAS rovercosim_services_core)
target_include_directories(rovercosim_services_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rovercosim_services_core
  PUBLIC rovercosim::terrain rovercosim::scenario_proto nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE rovercosim_warnings)

add_subdirectory(transport)

# Step protocol nodes, scenario set-up and the monolithic runner.
add_library(rovercosim_runtime
  src/run_setup.cpp
  src/nodes.cpp
  src/runner.cpp
  src/recorders.cpp
)
add_library(rovercosim::runtime ALIAS rovercosim_runtime)
target_link_libraries(rovercosim_runtime
  PUBLIC rovercosim::services_core rovercosim::plant rovercosim::terrain rovercosim::controller
         rovercosim::telemetry_summary rovercosim::transport
  PRIVATE rovercosim_warnings)

add_subdirectory(distributed)

add_executable(rovercosim
  cli/main.cpp
  cli/cmd_wheel.cpp
  cli/cmd_optimize_load.cpp
  cli/cmd_run.cpp
  cli/cmd_sweep.cpp
  cli/cmd_reproduce.cpp
  src/reproduce.cpp
  cli/cmd_node.cpp
  cli/cmd_telemetry.cpp
  cli/cmd_replay.cpp
)
target_compile_definitions(rovercosim PRIVATE ROVERCOSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(rovercosim PRIVATE
  rovercosim::distributed rovercosim::runtime rovercosim::services_core rovercosim::terrain rovercosim::controller rovercosim::scenario_proto
  nlohmann_json::nlohmann_json CLI11::CLI11 rovercosim_warnings)
# telemetry/replay commands: recordings and DDS replay.
target_link_libraries(rovercosim PRIVATE rovercosim::telemetry rovercosim::transport)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
