# Time to ready, plain and under DDS Security, side by side (bench_ready): the handshakes' cost
# and how often a node joined again.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench_ready ${CMAKE_CURRENT_LIST_DIR}/ready_bench.cpp)
target_link_libraries(bench_ready PRIVATE nlohmann_json::nlohmann_json rovercosim_warnings)
target_compile_definitions(bench_ready PRIVATE
  ROVERCOSIM_EXE="$<TARGET_FILE:rovercosim>"
  ROVERCOSIM_MAKE_PKI="${PROJECT_SOURCE_DIR}/security/make_pki.sh"
  ROVERCOSIM_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(bench_ready rovercosim)
