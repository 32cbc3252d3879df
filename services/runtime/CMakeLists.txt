# Runtime: the four step nodes behind one StepNode interface, scenario loading (JSON against
# idl/scenario.proto), the monolithic runner, the recorders of a run, its report (summary.json)
# and process spawning. Everything a shell needs to run the components; no DDS of its own
# (that is transport/), no knowledge of several processes (that is distributed/).
find_package(nlohmann_json 3 REQUIRED)
rovercosim_library(runtime
  SOURCES src/files.cpp src/scenario_json.cpp src/scenario_edit.cpp src/soil_loader.cpp src/run_setup.cpp src/step_node.cpp
          src/nodes/plant_node.cpp src/nodes/terrain_node.cpp src/nodes/controller_node.cpp src/nodes/logger_node.cpp
          src/runner.cpp src/recorders.cpp src/run_report.cpp src/process.cpp src/progress.cpp
  PUBLIC rovercosim::messages rovercosim::plant rovercosim::terrain rovercosim::controller
         rovercosim::telemetry rovercosim::transport rovercosim::scenario_proto
         nlohmann_json::nlohmann_json Threads::Threads)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
