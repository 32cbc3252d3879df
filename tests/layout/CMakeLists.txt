# The layout of the source tree (label "layout"): dependencies point down the layers
# (docs/architecture.md) and the check catches each kind of violation planted, the doc's layer
# table is the checker's, no function of any source folder outgrows a screen, the tests follow
# one scheme (labels, names), and the README lists the shipped scenarios and every folder.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layout.layers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.layer_table
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}
                 --check-doc ${PROJECT_SOURCE_DIR}/docs/architecture.md)
set(_rovercosim_source_folders messages terrain plant controller logger services tests bench examples)
list(TRANSFORM _rovercosim_source_folders PREPEND ${PROJECT_SOURCE_DIR}/)
add_test(NAME layout.function_length
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py --max 80
                 ${_rovercosim_source_folders})
set_tests_properties(layout.layers layout.layer_table layout.function_length PROPERTIES LABELS "layout;unit")
add_test(NAME layout.layers_planted
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.test_suite
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_suite.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.readme
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.layers_planted layout.test_suite layout.readme PROPERTIES LABELS "layout;unit")
