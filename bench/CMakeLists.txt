# Benchmarks (Google Benchmark and stand-alone drivers). They print numbers; they are not tests.
file(GLOB _rovercosim_bench_parts ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT _rovercosim_bench_parts)
foreach(_part IN LISTS _rovercosim_bench_parts)
  include(${_part})
endforeach()
