# Telemetry tests on real runs (label "telemetry"): a fixture runs the scenarios once, then
# the C++ tests and the official TypeScript reader check the recordings.
find_program(ROVERCOSIM_NODE node)
find_program(ROVERCOSIM_NPM npm)
find_package(nlohmann_json 3 REQUIRED)

set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME telemetry_fixture_runs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fixture.sh $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR} ${_work})
set_tests_properties(telemetry_fixture_runs PROPERTIES FIXTURES_SETUP telemetry_runs LABELS telemetry TIMEOUT 300)

add_executable(telemetry_tests telemetry_test.cpp)
target_link_libraries(telemetry_tests PRIVATE rovercosim::telemetry rovercosim::transport
  nlohmann_json::nlohmann_json GTest::gtest_main rovercosim_warnings)
target_compile_definitions(telemetry_tests PRIVATE
  ROVERCOSIM_TELEMETRY_WORK_DIR="${_work}" ROVERCOSIM_EXE="$<TARGET_FILE:rovercosim>")
add_dependencies(telemetry_tests rovercosim)
gtest_discover_tests(telemetry_tests
  PROPERTIES FIXTURES_REQUIRED telemetry_runs LABELS telemetry TIMEOUT 120)

if(ROVERCOSIM_NODE AND ROVERCOSIM_NPM)
  add_test(NAME telemetry_ts_reader_run
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_ts_reader.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
            ${_work}/run_a)
  set_tests_properties(telemetry_ts_reader_run PROPERTIES
    FIXTURES_REQUIRED telemetry_runs LABELS "telemetry;conformance" TIMEOUT 600)
else()
  message(STATUS "tests/telemetry: node/npm not found, TypeScript reader test not registered")
endif()
