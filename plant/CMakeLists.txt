# plant: 3D rigid multibody model of the RCP rover (STL + Eigen only).
add_library(rovercosim_plant STATIC
  src/params.cpp
  src/plant.cpp
)
add_library(rovercosim::plant ALIAS rovercosim_plant)
target_include_directories(rovercosim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rovercosim_plant PUBLIC Eigen3::Eigen PRIVATE rovercosim_warnings)
set_target_properties(rovercosim_plant PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(ROVERCOSIM_BUILD_TESTS)
  add_executable(plant_tests
    tests/test_spatial_dynamics.cpp
    tests/test_plant_physics.cpp
  )
  target_link_libraries(plant_tests PRIVATE rovercosim::plant GTest::gtest_main rovercosim_warnings)
  gtest_discover_tests(plant_tests)
endif()
