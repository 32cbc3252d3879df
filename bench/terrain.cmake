# Single-wheel force evaluation and quasi-static solve (Google Benchmark).
add_executable(bench_terrain ${CMAKE_CURRENT_LIST_DIR}/terrain_bench.cpp)
target_link_libraries(bench_terrain PRIVATE rovercosim::terrain benchmark::benchmark_main rovercosim_warnings)
