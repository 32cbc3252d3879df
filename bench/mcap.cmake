# MCAP writer throughput (stand-alone driver, prints numbers; not a test).
if(TARGET rovercosim_mcap AND TARGET rovercosim::telemetry)
  add_executable(bench_mcap ${CMAKE_CURRENT_LIST_DIR}/mcap_throughput.cpp)
  target_link_libraries(bench_mcap PRIVATE rovercosim_mcap rovercosim::telemetry rovercosim_warnings)
endif()
