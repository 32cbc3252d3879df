# The one schema of the co-simulation (header-only, depends on nothing): topic structs, their
# field lists, topic names and QoS classes, sample checks, and the rover layout.
add_library(rovercosim_messages INTERFACE)
add_library(rovercosim::messages ALIAS rovercosim_messages)
target_include_directories(rovercosim_messages INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(rovercosim_messages INTERFACE cxx_std_20)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
