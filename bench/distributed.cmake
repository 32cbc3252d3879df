# Distributed co-simulation benchmark: steps/s per vendor and mixed, the DDS round trip in the
# same run (bench_dds_roundtrip), monolithic steps/s, the ratio.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench_distributed ${CMAKE_CURRENT_LIST_DIR}/distributed_bench.cpp)
target_link_libraries(bench_distributed PRIVATE rovercosim::runtime nlohmann_json::nlohmann_json rovercosim_warnings)
target_compile_definitions(bench_distributed PRIVATE
  ROVERCOSIM_EXE="$<TARGET_FILE:rovercosim>"
  ROVERCOSIM_ROUNDTRIP_EXE="$<TARGET_FILE:bench_dds_roundtrip>"
  ROVERCOSIM_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(bench_distributed rovercosim bench_dds_roundtrip)
