# Study reproduction (issue 7): `rovercosim reproduce --quick` keeps every checked result inside
# its issue-7 tolerance; `rovercosim sweep` runs, combines and rejects bad keys. Label "reproduction".
find_package(nlohmann_json 3 REQUIRED)
add_executable(reproduction_tests reproduction_test.cpp)
target_link_libraries(reproduction_tests PRIVATE
  rovercosim::study nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main rovercosim_warnings)
target_compile_definitions(reproduction_tests PRIVATE
  ROVERCOSIM_EXE="$<TARGET_FILE:rovercosim>"
  ROVERCOSIM_SUITE_DIR="${PROJECT_SOURCE_DIR}/scenarios/study"
  ROVERCOSIM_KNOWN_MISSES="${CMAKE_CURRENT_SOURCE_DIR}/known_misses.txt")
add_dependencies(reproduction_tests rovercosim)
gtest_discover_tests(reproduction_tests PROPERTIES LABELS reproduction TIMEOUT 600)
