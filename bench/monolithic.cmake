# Monolithic co-simulation throughput (plain driver; prints steps/s for the slope-climb scenario).
if(TARGET rovercosim::runtime)
  add_executable(bench_monolithic ${CMAKE_CURRENT_LIST_DIR}/monolithic_bench.cpp)
  target_link_libraries(bench_monolithic PRIVATE rovercosim::runtime rovercosim_warnings)
  target_compile_definitions(bench_monolithic PRIVATE ROVERCOSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endif()
