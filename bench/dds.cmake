# DDS round-trip benchmark: two processes (the binary re-executes itself as the echo side), next
# to the vendors' baselines (ddsperf; a raw Fast DDS ping/pong with the same types).
add_executable(bench_dds_roundtrip ${CMAKE_CURRENT_LIST_DIR}/dds_roundtrip.cpp ${CMAKE_CURRENT_LIST_DIR}/fastdds_pingpong.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/ddsperf_baseline.cpp)
target_link_libraries(bench_dds_roundtrip PRIVATE rovercosim::transport rovercosim::runtime rovercosim::idl_fastdds
                                                  rovercosim_warnings)
