# Load-distribution controllers and the optimal load solver (study eq. 13).
# Pure library: STL + Eigen + NLopt; no DDS, protobuf or file I/O.
find_package(NLopt REQUIRED)

add_library(rovercosim_controller STATIC
  src/polynomial.cpp
  src/load_optimizer.cpp
  src/controllers.cpp
)
add_library(rovercosim::controller ALIAS rovercosim_controller)
target_include_directories(rovercosim_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rovercosim_controller
  PUBLIC Eigen3::Eigen
  PRIVATE NLopt::nlopt rovercosim_warnings)
target_compile_features(rovercosim_controller PUBLIC cxx_std_20)

if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
