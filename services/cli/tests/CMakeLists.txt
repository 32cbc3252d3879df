# Command-line behaviour of the real executable (exit codes, messages, outputs).
add_test(NAME cli.wheel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_wheel_test.sh $<TARGET_FILE:rovercosim>)
set_tests_properties(cli.wheel PROPERTIES LABELS "cli")
# `rovercosim wheel --passes 3` against the study's eq. 14 / eq. 16 pass curves (issue 20).
add_test(NAME cli.wheel_passes
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/wheel_passes_test.py $<TARGET_FILE:rovercosim>
          ${PROJECT_SOURCE_DIR}/scenarios/study/paper.json)
set_tests_properties(cli.wheel_passes PROPERTIES LABELS "cli")

# `rovercosim optimize-load`: the study's Tables 9 and 10, and bad input -> exit 2.
find_package(nlohmann_json 3 REQUIRED)
add_executable(cli_optimize_load_tests optimize_load_cli_test.cpp)
target_compile_definitions(cli_optimize_load_tests PRIVATE ROVERCOSIM_SUITE_DIR="${PROJECT_SOURCE_DIR}/scenarios/study")
target_link_libraries(cli_optimize_load_tests PRIVATE rovercosim::study nlohmann_json::nlohmann_json GTest::gtest
  rovercosim_warnings)
add_test(NAME cli.optimize_load COMMAND cli_optimize_load_tests $<TARGET_FILE:rovercosim>)
set_tests_properties(cli.optimize_load PROPERTIES LABELS "cli")

# A new user's first hour: steady windows that measure something, sweep rows that differ, --set,
# --out, result.json, a waiting node that says so, Ctrl-C. DDS domains 95 and 96 (the suite's
# fixed ids: services/transport/README.md).
add_test(NAME cli.first_hour
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/first_hour_test.py $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}/scenarios 95 96)
set_tests_properties(cli.first_hour PROPERTIES LABELS "cli" TIMEOUT 400)

# Progress on the terminal: a status line under a pseudo-terminal, none into a pipe (issue 15).
add_test(NAME cli.progress
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.py $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}/scenarios 94)
set_tests_properties(cli.progress PROPERTIES LABELS "cli" TIMEOUT 300)
