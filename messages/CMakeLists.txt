# The one schema of the co-simulation (header-only, depends on nothing): topic structs, their
# field lists, topic names and QoS classes, sample checks, the rover layout and the per-wheel
# interface of the cores.
add_library(rovercosim_messages INTERFACE)
add_library(rovercosim::messages ALIAS rovercosim_messages)
target_include_directories(rovercosim_messages INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(rovercosim_messages INTERFACE cxx_std_20)

# The schema printed as the files the code generators read (idl/dds.cmake, idl/proto.cmake run it
# at build time): the DDS IDL of the topics and the step topics' protobuf messages.
add_executable(rovercosim_schema tools/schema_gen.cpp)
target_link_libraries(rovercosim_schema PRIVATE rovercosim_messages rovercosim_warnings)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
