# Controllers in real runs (issue 6) and the example external controller. CTest label "controllers".
find_package(nlohmann_json 3 REQUIRED)

# The example is its own project-built program (examples/external_controller/CMakeLists.txt).

add_executable(external_controller_logic_tests external_controller_logic_test.cpp)
target_link_libraries(external_controller_logic_tests PRIVATE
  rovercosim::external_controller_logic GTest::gtest_main rovercosim_warnings)
gtest_discover_tests(external_controller_logic_tests TEST_PREFIX "controllers." DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS "unit")

# Runs `rovercosim run` on scenarios/controllers-*.json and compares summaries.
add_executable(controllers_run_tests controllers_run_test.cpp)
target_link_libraries(controllers_run_tests PRIVATE
  nlohmann_json::nlohmann_json GTest::gtest_main rovercosim_warnings)
target_compile_definitions(controllers_run_tests PRIVATE
  ROVERCOSIM_EXE="$<TARGET_FILE:rovercosim>"
  ROVERCOSIM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(controllers_run_tests rovercosim)
gtest_discover_tests(controllers_run_tests TEST_PREFIX "controllers." DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS controllers TIMEOUT 120)

# The example as a separate process over real DDS against a stand-in plant built on the
# project's transport (both vendors on the plant side).
add_executable(external_controller_dds_tests external_controller_dds_test.cpp)
target_link_libraries(external_controller_dds_tests PRIVATE
  rovercosim::transport GTest::gtest_main rovercosim_warnings rovercosim_test_watchdog)
target_compile_definitions(external_controller_dds_tests PRIVATE
  ROVERCOSIM_EXTERNAL_CONTROLLER_EXE="$<TARGET_FILE:rovercosim_external_controller>")
add_dependencies(external_controller_dds_tests rovercosim_external_controller)
gtest_discover_tests(external_controller_dds_tests TEST_PREFIX "controllers." DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS controllers TIMEOUT 120)

# End to end: the example drives a distributed real-time run with controller.mode "external"
# (external_realtime_test.sh). Domain ids 82..85 belong to these tests. "nodes": the four
# runtime processes started one by one (`rovercosim node`, as on several hosts); "run": the
# launcher (`rovercosim run --mode distributed --realtime`). PROCESSORS 2: a real-time run
# wants the machine's two cores to itself.
find_program(ROVERCOSIM_NODE_JS node)
if(ROVERCOSIM_NODE_JS)
  function(rovercosim_external_realtime_test name dds domain launch)
    add_test(NAME controllers.external_realtime.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/external_realtime_test.sh
                     $<TARGET_FILE:rovercosim> $<TARGET_FILE:rovercosim_external_controller>
                     ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR}/work/external-realtime-${name}
                     ${dds} ${domain} ${launch})
    set_tests_properties(controllers.external_realtime.${name} PROPERTIES
      LABELS "controllers;distributed" TIMEOUT 150 PROCESSORS 2)
  endfunction()
  rovercosim_external_realtime_test(nodes.fastdds fastdds 82 nodes)
  rovercosim_external_realtime_test(nodes.cyclonedds cyclonedds 83 nodes)
  rovercosim_external_realtime_test(run.fastdds fastdds 84 run)
  rovercosim_external_realtime_test(run.mixed mixed 85 run)
else()
  message(STATUS "tests/controllers: node (nodejs) not found, external_realtime tests not registered")
endif()
