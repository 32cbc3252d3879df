cmake_minimum_required(VERSION 3.22)
project(rovercosim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROVERCOSIM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(ROVERCOSIM_BUILD_TESTS "Build the test suite" ON)
option(ROVERCOSIM_BUILD_BENCH "Build the benchmarks" ON)

# Warnings for project code only (not for generated code, see rovercosim_warnings).
add_library(rovercosim_warnings INTERFACE)
target_compile_options(rovercosim_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ROVERCOSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/RovercosimLibrary.cmake)

# Install layout (`cmake --install BUILD --prefix P`): P/bin/rovercosim and its data in
# P/share/rovercosim. The executable finds the data relative to itself, through this path.
include(GNUInstallDirs)
set(ROVERCOSIM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/rovercosim)
file(RELATIVE_PATH ROVERCOSIM_DATA_RELDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/rovercosim)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

if(ROVERCOSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(ROVERCOSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Layers, bottom up (docs/architecture.md; tests/layout checks that dependencies only point down):
# the message schema (messages/ prints the DDS IDL and the step topics' protobuf that idl/
# compiles), the numerical cores (STL + Eigen only), telemetry, then the co-simulation runtime in
# services/ (transport, runtime, distributed, study, cli).
add_subdirectory(messages)
add_subdirectory(idl)
add_subdirectory(terrain)
add_subdirectory(plant)
add_subdirectory(controller)
add_subdirectory(logger)
add_subdirectory(services)
add_subdirectory(examples)

# What the installed rovercosim reads at run time besides itself (it spawns only itself): the
# shipped scenarios and the study suite with the study's numbers (`reproduce`), and the
# credentials script of secure runs (docs/security.md).
install(DIRECTORY scenarios DESTINATION ${ROVERCOSIM_INSTALL_DATADIR} FILES_MATCHING PATTERN "*.json")
install(PROGRAMS security/make_pki.sh DESTINATION ${ROVERCOSIM_INSTALL_DATADIR}/security)
if(ROVERCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROVERCOSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
