# The study: reproducing its results (sections from a run table, checks, report, plots) and
# parameter sweeps. Runs simulations as worker processes of the `rovercosim` executable.
find_package(nlohmann_json 3 REQUIRED)
rovercosim_library(study
  SOURCES src/paper.cpp src/sweep.cpp src/sections_common.cpp src/section_curves.cpp src/section_runs.cpp
          src/section_soil_models.cpp src/reproduce.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE rovercosim::runtime rovercosim::terrain rovercosim::controller rovercosim::telemetry rovercosim::messages)
# Where findSuite looks without --suite (paper.cpp): the installed data, then this source tree.
set_source_files_properties(src/paper.cpp PROPERTIES COMPILE_DEFINITIONS
  "ROVERCOSIM_DATA_RELDIR=\"${ROVERCOSIM_DATA_RELDIR}\";ROVERCOSIM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

if(ROVERCOSIM_BUILD_TESTS)
  add_executable(study_tests tests/study_test.cpp)
  target_link_libraries(study_tests PRIVATE rovercosim::study rovercosim::controller rovercosim::telemetry
    GTest::gtest_main rovercosim_warnings)
  target_compile_definitions(study_tests PRIVATE ROVERCOSIM_SUITE_DIR="${PROJECT_SOURCE_DIR}/scenarios/study")
  gtest_discover_tests(study_tests TEST_PREFIX "study." PROPERTIES LABELS "unit")
endif()
