# Telemetry recorder: MCAP writer/reader (spec-conformant, no external MCAP library) and
# protobuf schema helpers.
find_package(Protobuf REQUIRED)

add_library(rovercosim_mcap
  src/mcap_crc.cpp
  src/mcap_writer.cpp
  src/mcap_reader.cpp
  src/mcap_protobuf.cpp)
add_library(rovercosim::mcap ALIAS rovercosim_mcap)
target_include_directories(rovercosim_mcap PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(rovercosim_mcap PUBLIC cxx_std_20)
# Public: callers of buildFileDescriptorSet hold protobuf descriptors anyway.
target_link_libraries(rovercosim_mcap PUBLIC protobuf::libprotobuf PRIVATE rovercosim_warnings)

# Run telemetry: steady-state summary and per-step CSV (shared by `run` and `telemetry
# summary`), the MCAP recorder and reader of the step topics (protobuf, idl/telemetry.proto)
# and the standard gnuplot plots. One library, because the runtime (services/) links it under
# its historical name telemetry_summary. Protobuf types stay inside: headers name domain structs.
find_package(nlohmann_json 3 REQUIRED)
add_library(rovercosim_telemetry_summary src/summary.cpp src/telemetry.cpp src/plots.cpp)
add_library(rovercosim::telemetry_summary ALIAS rovercosim_telemetry_summary)
add_library(rovercosim::telemetry ALIAS rovercosim_telemetry_summary)
target_include_directories(rovercosim_telemetry_summary PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rovercosim_telemetry_summary
  PUBLIC nlohmann_json::nlohmann_json rovercosim::mcap
  PRIVATE rovercosim::telemetry_proto rovercosim_warnings)
target_compile_definitions(rovercosim_telemetry_summary PRIVATE ROVERCOSIM_VERSION="${PROJECT_VERSION}")
# Domain structs of the topics (header-only part of services/).
target_include_directories(rovercosim_telemetry_summary PUBLIC ${PROJECT_SOURCE_DIR}/services/include)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
