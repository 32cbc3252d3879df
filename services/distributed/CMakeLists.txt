# Distributed shell: one process per node over DDS. The node process loop, the coordinator, the
# launcher of `run --mode distributed`, heartbeats, the silence judge and test fault injection.
find_package(nlohmann_json 3 REQUIRED)
rovercosim_library(distributed
  SOURCES src/reports.cpp src/heartbeat.cpp src/fault.cpp src/progress.cpp src/node_process.cpp src/coordinator.cpp src/launcher.cpp
  PUBLIC rovercosim::runtime rovercosim::live rovercosim::transport rovercosim::messages
  PRIVATE nlohmann_json::nlohmann_json)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
