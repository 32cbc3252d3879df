# Sweep scaling: the same 8-run sweep with 1 and with 2 worker processes, side by side.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench_sweep ${CMAKE_CURRENT_LIST_DIR}/sweep_bench.cpp)
target_link_libraries(bench_sweep PRIVATE nlohmann_json::nlohmann_json rovercosim_warnings)
target_compile_definitions(bench_sweep PRIVATE
  ROVERCOSIM_EXE="$<TARGET_FILE:rovercosim>"
  ROVERCOSIM_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(bench_sweep rovercosim)
