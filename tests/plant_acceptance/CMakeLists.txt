# Issue-3 plant acceptance tests: the monolithic co-simulation against hand statics, winch
# kinematics, multipass and the study's torque-step pattern, expected values computed from the
# run's parameters. Label "plant".
add_executable(plant_acceptance_tests plant_acceptance_test.cpp)
target_link_libraries(plant_acceptance_tests PRIVATE
  rovercosim::runtime rovercosim::plant GTest::gtest GTest::gtest_main rovercosim_warnings)
target_compile_definitions(plant_acceptance_tests PRIVATE
  PLANT_ACCEPTANCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ROVERCOSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(plant_acceptance_tests PROPERTIES LABELS plant TIMEOUT 120)
