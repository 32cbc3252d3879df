# The live view and the 3D scene checked with Foxglove's own npm packages (run_foxglove_test.sh).
# Needs node + npm with access to the npm registry, like tests/mcap_conformance.
find_program(ROVERCOSIM_NODE node)
find_program(ROVERCOSIM_NPM npm)
if(NOT (ROVERCOSIM_NODE AND ROVERCOSIM_NPM))
  message(STATUS "foxglove: node/npm not found, Foxglove tests not registered")
  return()
endif()
foreach(check schemas mcap live stall)
  add_test(NAME foxglove.${check}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_foxglove_test.sh $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR} ${check})
  set_tests_properties(foxglove.${check} PROPERTIES LABELS "foxglove;conformance" TIMEOUT 600)
endforeach()
