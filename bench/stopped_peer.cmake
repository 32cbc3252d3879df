# A stopped peer beside a writer, Fast DDS with and without shared memory and Cyclone DDS, side by
# side (bench_stopped_peer): the cause of the shared silence of issue 28.
add_executable(bench_stopped_peer ${CMAKE_CURRENT_LIST_DIR}/stopped_peer_bench.cpp)
target_link_libraries(bench_stopped_peer PRIVATE rovercosim::transport rovercosim_warnings)
