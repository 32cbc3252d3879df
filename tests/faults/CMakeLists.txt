# Process-fault matrix (issue 8, item 3; label "faults"): kill -9, SIGSTOP (hung) and exit with
# an error, for each role, at a step drawn from a generator seeded with the case's domain id
# (53..67). Vendors rotate over the cases so each role fails under each vendor set once.
# ROVERCOSIM_FAULT's parsing and the silence judge are unit-tested in services/distributed/tests.

find_program(ROVERCOSIM_NODE_JS node)
if(NOT ROVERCOSIM_NODE_JS)
  message(STATUS "tests/faults: node (nodejs) not found, tests not registered")
  return()
endif()

set(_vendors fastdds cyclonedds mixed)
set(_domain 53)
set(_i 0)
foreach(mode kill stop exit)
  foreach(role plant terrain controller logger coordinator)
    math(EXPR _v "${_i} % 3")
    list(GET _vendors ${_v} dds)
    set(name faults.${mode}.${role})
    add_test(NAME ${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_test.sh $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}/scenarios
              ${CMAKE_CURRENT_BINARY_DIR}/work/${mode}-${role} ${dds} ${_domain} ${role} ${mode})
    set_tests_properties(${name} PROPERTIES LABELS "faults" TIMEOUT 90)
    math(EXPR _domain "${_domain} + 1")
    math(EXPR _i "${_i} + 1")
  endforeach()
endforeach()
# A node alive but not stepping (hold): the logger after the plant finished (domain 97).
add_test(NAME faults.hold.logger
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hold_test.sh $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}/scenarios
          ${CMAKE_CURRENT_BINARY_DIR}/work/hold-logger fastdds 97)
set_tests_properties(faults.hold.logger PROPERTIES LABELS "faults" TIMEOUT 90)
