# Unit tests of the controller library, and a test of `rovercosim optimize-load`.
find_package(nlohmann_json 3 REQUIRED)
set(_paper_json "${ROVERCOSIM_SHARED_DIR}/reference/paper.json")

add_executable(controller_tests
  polynomial_test.cpp
  load_optimizer_test.cpp
  controllers_test.cpp
)
target_compile_definitions(controller_tests PRIVATE ROVERCOSIM_PAPER_JSON="${_paper_json}")
target_link_libraries(controller_tests PRIVATE
  rovercosim::controller nlohmann_json::nlohmann_json GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(controller_tests TEST_PREFIX "controller." DISCOVERY_TIMEOUT 30)

# Runs the real executable (target of services/): Tables 9 and 10 and bad input → exit 2.
add_executable(controller_cli_tests optimize_load_cli_test.cpp)
target_compile_definitions(controller_cli_tests PRIVATE ROVERCOSIM_PAPER_JSON="${_paper_json}")
target_link_libraries(controller_cli_tests PRIVATE
  nlohmann_json::nlohmann_json GTest::gtest rovercosim_warnings)
add_test(NAME controller.optimize_load_cli
         COMMAND controller_cli_tests $<TARGET_FILE:rovercosim>)
