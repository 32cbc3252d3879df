# Transport: the interface the nodes talk through and its backends, in-memory (src/memory),
# Fast DDS (src/fastdds) and Cyclone DDS (src/cyclonedds). Depends on the message schema only;
# the vendors' generated types and converters stay inside.
find_package(Threads REQUIRED)
# Vendor libraries are private: public headers only name the project's own types.
rovercosim_library(transport
  SOURCES src/qos.cpp src/factory.cpp src/domain_id.cpp src/memory/memory_transport.cpp
          src/fastdds/fastdds_convert.cpp src/fastdds/fastdds_transport.cpp
          src/cyclonedds/cyclonedds_convert.cpp src/cyclonedds/cyclonedds_transport.cpp
  PUBLIC rovercosim::messages Threads::Threads
  PRIVATE rovercosim::idl_fastdds rovercosim::idl_cyclonedds)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
