# The co-simulation runtime, one library per layer (docs/architecture.md):
#   transport/    the Transport interface and its backends (memory, Fast DDS, Cyclone DDS)
#   runtime/      step nodes, scenario loading, monolithic runner, recorders, process spawning
#   live/         the Foxglove WebSocket live view of a run
#   distributed/  one process per node: node process, coordinator, launcher, heartbeats, faults
#   study/        the study's reproduction and parameter sweeps
#   cli/          the `rovercosim` executable, one file per sub-command
add_subdirectory(transport)
add_subdirectory(runtime)
add_subdirectory(live)
add_subdirectory(distributed)
add_subdirectory(study)
add_subdirectory(cli)
