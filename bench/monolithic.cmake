# Monolithic co-simulation throughput (plain driver; prints steps/s for the slope-climb scenario).
if(TARGET rovercosim::runtime)
  add_executable(bench_monolithic ${CMAKE_CURRENT_LIST_DIR}/monolithic_bench.cpp)
  target_link_libraries(bench_monolithic PRIVATE rovercosim::runtime rovercosim_warnings)
  target_compile_definitions(bench_monolithic PRIVATE ROVERCOSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  # The soil models side by side: full-rover steps/s per model, the SCM grid's memory.
  add_executable(bench_soil_models ${CMAKE_CURRENT_LIST_DIR}/soil_models_bench.cpp)
  target_link_libraries(bench_soil_models PRIVATE rovercosim::runtime rovercosim_warnings)
  target_compile_definitions(bench_soil_models PRIVATE ROVERCOSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endif()
