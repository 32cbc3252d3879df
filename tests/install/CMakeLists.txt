# `cmake --install` puts a working rovercosim in a prefix (label "install"): the installed binary,
# run from another folder, runs an installed scenario monolithic and distributed (DDS domain 93,
# above the other tests' fixed ids 41..92) and finds the installed study suite.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/install: python3 not found, install test not registered")
  return()
endif()
add_test(NAME install.prefix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${Python3_EXECUTABLE} 93)
set_tests_properties(install.prefix PROPERTIES LABELS "install;cli" TIMEOUT 120)
