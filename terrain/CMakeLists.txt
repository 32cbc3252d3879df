# Wheel–soil contact models, soil parameter sets, multipass soil state. STL + Eigen only.
rovercosim_library(terrain
  SOURCES src/quadrature.cpp src/root_find.cpp src/soil.cpp src/wheel_soil.cpp src/terrain_model.cpp
          src/scm_model.cpp src/table_model.cpp src/soil_models.cpp
  PUBLIC Eigen3::Eigen rovercosim::messages)

if(ROVERCOSIM_BUILD_TESTS)
  add_executable(terrain_tests tests/wheel_soil_test.cpp tests/terrain_model_test.cpp tests/soil_models_test.cpp)
  target_link_libraries(terrain_tests PRIVATE rovercosim::terrain GTest::gtest_main rovercosim_warnings)
  gtest_discover_tests(terrain_tests PROPERTIES LABELS "unit")
endif()
