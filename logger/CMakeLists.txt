# Telemetry: the MCAP writer/reader (from the published spec; no MCAP library is packaged for
# Debian), the recorder and reader of the step topics (protobuf, idl/telemetry.proto), the
# per-step table (CSV columns), steady-state summaries and the gnuplot plots. Depends on the
# message schema only (messages/); protobuf types stay inside.
find_package(Protobuf REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Public protobuf: callers of buildFileDescriptorSet hold protobuf descriptors anyway.
rovercosim_library(mcap
  SOURCES src/mcap_crc.cpp src/mcap_writer.cpp src/mcap_reader.cpp src/mcap_protobuf.cpp
  PUBLIC protobuf::libprotobuf)
rovercosim_library(telemetry
  SOURCES src/columns.cpp src/summary.cpp src/telemetry.cpp src/gnuplot.cpp src/plots.cpp
  PUBLIC rovercosim::messages rovercosim::mcap nlohmann_json::nlohmann_json
  PRIVATE rovercosim::telemetry_proto)
target_compile_definitions(rovercosim_telemetry PRIVATE ROVERCOSIM_VERSION="${PROJECT_VERSION}")

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
