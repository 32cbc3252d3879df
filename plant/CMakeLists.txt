# plant: 3D rigid multibody model of the RCP rover (STL + Eigen only).
rovercosim_library(plant SOURCES src/params.cpp src/plant.cpp PUBLIC Eigen3::Eigen rovercosim::messages)
set_target_properties(rovercosim_plant PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(ROVERCOSIM_BUILD_TESTS)
  add_executable(plant_tests
    tests/spatial_dynamics_test.cpp
    tests/plant_physics_test.cpp
    tests/fixed_lu_test.cpp
  )
  target_link_libraries(plant_tests PRIVATE rovercosim::plant GTest::gtest_main rovercosim_warnings)
  gtest_discover_tests(plant_tests TEST_PREFIX "plant." PROPERTIES LABELS "unit")
endif()
