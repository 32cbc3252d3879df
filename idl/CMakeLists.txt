# Message schemas: DDS topics (.idl, types generated per vendor at build time) and
# protobuf schemas (.proto) for scenarios and telemetry.
include(${CMAKE_CURRENT_SOURCE_DIR}/proto.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/dds.cmake OPTIONAL)
