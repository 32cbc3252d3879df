# Fuzz targets (libFuzzer) for the parsers and validators that take bytes from outside:
# scenario JSON, step-topic samples, MCAP files. Three kinds of build use this folder:
#  - any compiler: each target's LLVMFuzzerTestOneInput is linked with replay_main.cpp and run
#    over the committed corpus and the regression inputs (tests fuzz_replay_*, fast);
#  - any compiler: test fuzz_short runs run_fuzz.sh, which configures a separate clang build
#    with ROVERCOSIM_FUZZ=ON and runs each fuzzer for a bounded time (label "fuzz");
#  - clang with ROVERCOSIM_FUZZ=ON (what run_fuzz.sh configures): the real fuzzers, linked
#    with -fsanitize=fuzzer. Libraries must be built with coverage + sanitizers, which
#    run_fuzz.sh passes in CMAKE_CXX_FLAGS (-fsanitize=fuzzer-no-link,address,undefined).
option(ROVERCOSIM_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
set(ROVERCOSIM_FUZZ_BUDGET_S 20 CACHE STRING "Seconds each fuzzer runs in the fuzz_short test")

set(_fuzz_targets scenario samples mcap)
set(_fuzz_libs_scenario rovercosim::runtime)
set(_fuzz_libs_samples rovercosim::messages)
set(_fuzz_libs_mcap rovercosim::mcap)

if(ROVERCOSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROVERCOSIM_FUZZ=ON needs clang (libFuzzer); CMAKE_CXX_COMPILER_ID is "
                        "${CMAKE_CXX_COMPILER_ID}. Use tests/fuzz/run_fuzz.sh.")
  endif()
  foreach(_t IN LISTS _fuzz_targets)
    add_executable(fuzz_${_t} fuzz_${_t}.cpp)
    target_compile_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${_t} PRIVATE ${_fuzz_libs_${_t}} rovercosim_warnings)
  endforeach()
  # The clang fuzz tree only builds the fuzzers; the tests below belong to the normal build.
  return()
endif()

# Corpus replay with any compiler: same entry points, a plain main().
foreach(_t IN LISTS _fuzz_targets)
  add_executable(fuzz_${_t}_replay fuzz_${_t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${_t}_replay PRIVATE ${_fuzz_libs_${_t}} rovercosim_warnings)
  add_test(NAME fuzz_replay_${_t}
    COMMAND fuzz_${_t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_t}
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_t})
  set_tests_properties(fuzz_replay_${_t} PROPERTIES LABELS "fuzz;fuzz_replay" TIMEOUT 120)
endforeach()

# Writes the MCAP seed files of corpus/mcap (run by hand; the outputs are committed).
add_executable(fuzz_make_mcap_seeds make_mcap_seeds.cpp)
target_link_libraries(fuzz_make_mcap_seeds PRIVATE rovercosim::mcap rovercosim_warnings)

# Bounded libFuzzer run of every target in a separate clang build (skips if clang is absent).
# The first run builds that tree (several minutes on 2 cores); later runs are incremental.
math(EXPR _fuzz_timeout "${ROVERCOSIM_FUZZ_BUDGET_S} * 3 + 1800")
add_test(NAME fuzz_short
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh
          --budget ${ROVERCOSIM_FUZZ_BUDGET_S} --build-dir ${CMAKE_CURRENT_BINARY_DIR}/clang-build
          --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(fuzz_short PROPERTIES LABELS "fuzz" TIMEOUT ${_fuzz_timeout}
  SKIP_REGULAR_EXPRESSION "fuzz: SKIP" RESOURCE_LOCK rovercosim_fuzz_tree)
# The unit tests once under AddressSanitizer (with leak checks) and UndefinedBehaviorSanitizer,
# in the same clang tree after the fuzzers (its instrumented libraries are reused).
add_test(NAME sanitize_units
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh --units --build-dir ${CMAKE_CURRENT_BINARY_DIR}/clang-build
          --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(sanitize_units PROPERTIES LABELS "fuzz;sanitize" TIMEOUT 1800 DEPENDS fuzz_short
  SKIP_REGULAR_EXPRESSION "fuzz: SKIP" RESOURCE_LOCK rovercosim_fuzz_tree)

# Minimal reproducers (GoogleTest) of bugs the fuzzers found; inputs in regressions/<target>/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/CMakeLists.txt)
  add_subdirectory(regressions)
endif()
