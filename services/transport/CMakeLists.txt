# Transport backends: in-memory, Fast DDS and Cyclone DDS (converters live here only).
add_library(rovercosim_transport
  src/memory_transport.cpp
  src/factory.cpp
  src/domain_id.cpp
  src/fastdds_convert.cpp
  src/fastdds_transport.cpp
  src/cyclonedds_convert.cpp
  src/cyclonedds_transport.cpp
)
add_library(rovercosim::transport ALIAS rovercosim_transport)
target_include_directories(rovercosim_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Vendor libraries are private: public headers only name the project's own types.
target_link_libraries(rovercosim_transport
  PUBLIC rovercosim::services_core Threads::Threads
  PRIVATE rovercosim::idl_fastdds rovercosim::idl_cyclonedds rovercosim_warnings)

if(ROVERCOSIM_BUILD_TESTS OR NOT DEFINED ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
