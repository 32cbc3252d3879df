# Protobuf schemas: scenario files and (later) telemetry. Generated into the build tree.
find_package(Protobuf REQUIRED)
set(_rovercosim_proto_out ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${_rovercosim_proto_out})
add_library(rovercosim_scenario_proto STATIC options.proto scenario.proto)
add_library(rovercosim::scenario_proto ALIAS rovercosim_scenario_proto)
protobuf_generate(TARGET rovercosim_scenario_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${_rovercosim_proto_out})
target_include_directories(rovercosim_scenario_proto PUBLIC ${_rovercosim_proto_out})
target_link_libraries(rovercosim_scenario_proto PUBLIC protobuf::libprotobuf)
set_target_properties(rovercosim_scenario_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Telemetry schemas of the MCAP recordings (logger/, `rovercosim telemetry`, replay).
add_library(rovercosim_telemetry_proto STATIC telemetry.proto)
add_library(rovercosim::telemetry_proto ALIAS rovercosim_telemetry_proto)
protobuf_generate(TARGET rovercosim_telemetry_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${_rovercosim_proto_out})
target_include_directories(rovercosim_telemetry_proto PUBLIC ${_rovercosim_proto_out})
target_link_libraries(rovercosim_telemetry_proto PUBLIC protobuf::libprotobuf)
set_target_properties(rovercosim_telemetry_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
