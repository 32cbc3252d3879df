# Distributed shell: node process loop, coordinator, launcher (one process per node over DDS).
add_library(rovercosim_distributed
  src/reports.cpp
  src/heartbeat.cpp
  src/fault.cpp
  src/node_process.cpp
  src/coordinator.cpp
  src/launcher.cpp
)
add_library(rovercosim::distributed ALIAS rovercosim_distributed)
target_link_libraries(rovercosim_distributed
  PUBLIC rovercosim::runtime rovercosim::transport
  PRIVATE rovercosim_warnings)
