# The layout of the source tree (label "layout"): dependencies point down the layers
# (docs/architecture.md), the doc's layer table is the checker's, and no function of the
# runtime layers outgrows a screen.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layout.layers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.layer_table
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}
                 --check-doc ${PROJECT_SOURCE_DIR}/docs/architecture.md)
add_test(NAME layout.function_length
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py --max 80
                 ${PROJECT_SOURCE_DIR}/services/runtime ${PROJECT_SOURCE_DIR}/services/distributed
                 ${PROJECT_SOURCE_DIR}/services/study ${PROJECT_SOURCE_DIR}/services/cli)
set_tests_properties(layout.layers layout.layer_table layout.function_length PROPERTIES LABELS "layout;unit")
