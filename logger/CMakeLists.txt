# Telemetry: the MCAP writer/reader (from the published spec; no MCAP library is packaged for
# Debian), the recorder and reader of the step topics (protobuf, telemetry.proto), the
# per-step table (CSV columns), steady-state summaries and the gnuplot plots. Depends on the
# message schema only (messages/); protobuf types stay inside.
find_package(Protobuf REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The CSV's shortest round-trip doubles take their digits from fmt's Dragonbox (src/shortest_double.cpp).
find_package(fmt 9 REQUIRED)

# Public protobuf: callers of buildFileDescriptorSet hold protobuf descriptors anyway.
rovercosim_library(mcap
  SOURCES src/mcap_crc.cpp src/mcap_writer.cpp src/mcap_reader.cpp src/mcap_protobuf.cpp
  PUBLIC protobuf::libprotobuf)
# The commit the plots' titles name (rovercosim/logger/build_info.hpp): a source generated in the
# build tree, written at configure time so it exists, and refreshed on every build.
find_package(Git QUIET)
set(_build_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.cpp)
set(_build_commit_cmd ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_build_commit_cpp}
    -DGIT=${GIT_EXECUTABLE} -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated)
execute_process(COMMAND ${_build_commit_cmd})
add_custom_target(rovercosim_build_commit ALL COMMAND ${_build_commit_cmd} BYPRODUCTS ${_build_commit_cpp}
                  COMMENT "build commit" VERBATIM)

rovercosim_library(telemetry
  SOURCES src/columns.cpp src/summary.cpp src/telemetry.cpp src/gnuplot.cpp src/plots.cpp src/scene.cpp src/scene_render.cpp src/shortest_double.cpp src/async_sink.cpp ${_build_commit_cpp}
  PUBLIC rovercosim::messages rovercosim::mcap nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE rovercosim::telemetry_proto rovercosim::foxglove_proto fmt::fmt)
target_compile_definitions(rovercosim_telemetry PRIVATE ROVERCOSIM_VERSION="${PROJECT_VERSION}")
add_dependencies(rovercosim_telemetry rovercosim_build_commit)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
