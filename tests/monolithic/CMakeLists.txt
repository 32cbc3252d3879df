# Issue-3 monolithic co-simulation checks, run against the real rovercosim executable.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET rovercosim)
  foreach(_check symmetry dt-convergence bit-identical statics-sum bad-scenarios)
    add_test(NAME monolithic.${_check}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/monolithic_test.py
                     $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}/scenarios ${_check})
    set_tests_properties(monolithic.${_check} PROPERTIES LABELS "monolithic" TIMEOUT 120)
  endforeach()
endif()
