# Conformance of our MCAP files with the official TypeScript reader (@mcap/core from npm).
# Needs node + npm with access to the npm registry; label "conformance" so it can be selected
# (ctest -L conformance) or excluded (ctest -LE conformance) on offline machines.
find_program(ROVERCOSIM_NODE node)
find_program(ROVERCOSIM_NPM npm)
find_package(nlohmann_json 3 REQUIRED)

if(NOT TARGET rovercosim_mcap_test_proto)
  message(STATUS "mcap_conformance: logger tests disabled, skipping")
  return()
endif()

add_executable(mcap_conformance_writer conformance_writer.cpp)
target_link_libraries(mcap_conformance_writer PRIVATE rovercosim_mcap rovercosim_mcap_test_proto
  nlohmann_json::nlohmann_json rovercosim_warnings)

if(ROVERCOSIM_NODE AND ROVERCOSIM_NPM)
  add_test(NAME mcap_conformance_ts_reader
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_conformance.sh
            $<TARGET_FILE:mcap_conformance_writer> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(mcap_conformance_ts_reader PROPERTIES LABELS "conformance;mcap" TIMEOUT 600)
else()
  message(STATUS "mcap_conformance: node/npm not found, conformance test not registered")
endif()
