# Load-distribution controllers and the optimal load solver (study eq. 13).
# Pure library: STL + Eigen + NLopt; no DDS, protobuf or file I/O.
find_package(NLopt REQUIRED)

rovercosim_library(controller
  SOURCES src/polynomial.cpp src/load_optimizer.cpp src/controllers.cpp
  PUBLIC Eigen3::Eigen rovercosim::messages
  PRIVATE NLopt::nlopt)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
