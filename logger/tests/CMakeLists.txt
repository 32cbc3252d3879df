# Unit tests of the MCAP writer/reader, the per-step columns, the plots' gnuplot script, the
# steady-state summary and the 3D scene. The test .proto is compiled here (never committed).
set(_proto_dir ${CMAKE_CURRENT_SOURCE_DIR}/proto)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/proto_gen)
file(MAKE_DIRECTORY ${_gen_dir})
set(_gen_srcs)
foreach(_name mcap_test_common mcap_test)
  add_custom_command(
    OUTPUT ${_gen_dir}/${_name}.pb.cc ${_gen_dir}/${_name}.pb.h
    COMMAND protobuf::protoc --cpp_out=${_gen_dir} -I ${_proto_dir} -I ${Protobuf_INCLUDE_DIRS}
            ${_proto_dir}/${_name}.proto
    DEPENDS ${_proto_dir}/${_name}.proto
    COMMENT "protoc ${_name}.proto"
    VERBATIM)
  list(APPEND _gen_srcs ${_gen_dir}/${_name}.pb.cc)
endforeach()
add_library(rovercosim_mcap_test_proto STATIC ${_gen_srcs})
target_include_directories(rovercosim_mcap_test_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/proto_gen)
target_link_libraries(rovercosim_mcap_test_proto PUBLIC protobuf::libprotobuf)
# tests/mcap_conformance links rovercosim_mcap_test_proto too (same recording schema).

add_executable(mcap_tests mcap_test.cpp)
target_link_libraries(mcap_tests PRIVATE rovercosim_mcap rovercosim_mcap_test_proto GTest::gtest_main
  rovercosim_warnings)
gtest_discover_tests(mcap_tests TEST_PREFIX "mcap." PROPERTIES LABELS "unit")

add_executable(telemetry_unit_tests columns_test.cpp plots_test.cpp proto_wire_test.cpp shortest_double_test.cpp
  async_sink_test.cpp summary_test.cpp scene_test.cpp)
# proto_wire_test and shortest_double_test check private parts of the logger (its protobuf codec,
# its double formatter) against what they replace (protobuf's serialiser, std::to_chars).
target_include_directories(telemetry_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(telemetry_unit_tests PRIVATE rovercosim::telemetry rovercosim::telemetry_proto
  rovercosim::foxglove_proto GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(telemetry_unit_tests TEST_PREFIX "logger." PROPERTIES LABELS "unit")
