# DDS round-trip benchmark: two processes (the binary re-executes itself as the echo side).
add_executable(bench_dds_roundtrip ${CMAKE_CURRENT_LIST_DIR}/dds_roundtrip.cpp)
target_link_libraries(bench_dds_roundtrip PRIVATE rovercosim::transport rovercosim::runtime rovercosim_warnings)
