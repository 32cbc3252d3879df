# The soil models behind one interface, one header per idea (include/rovercosim/terrain/):
# soil_params (soil sets, multipass update), wong_reece_wheel (one wheel's stresses and forces),
# soil_grid (multipass soil state), terrain_params, rolling_contact, soil_model (the interface),
# wong_reece_model, scm_model, table_model, make_soil_model. STL + Eigen only.
rovercosim_library(terrain
  SOURCES src/quadrature.cpp src/root_find.cpp src/soil_params.cpp src/wong_reece_wheel.cpp src/terrain_params.cpp
          src/soil_grid.cpp src/rolling_contact.cpp src/wong_reece_model.cpp src/scm_model.cpp src/table_model.cpp
          src/make_soil_model.cpp
  PUBLIC Eigen3::Eigen rovercosim::messages)

if(ROVERCOSIM_BUILD_TESTS)
  add_executable(terrain_tests tests/wong_reece_wheel_test.cpp tests/wong_reece_model_test.cpp
                               tests/make_soil_model_test.cpp tests/scm_model_test.cpp tests/table_model_test.cpp)
  target_link_libraries(terrain_tests PRIVATE rovercosim::terrain GTest::gtest_main rovercosim_warnings)
  gtest_discover_tests(terrain_tests TEST_PREFIX "terrain." PROPERTIES LABELS "unit")
endif()
