# The soil models in real runs (label "terrain"): monolithic = distributed for every model on
# every shipped scenario, the table model against the Wong–Reece run, SCM ruts and multipass,
# saved soil, bad input; and the example external terrain driving a distributed run. DDS domain
# ids 86..91 belong to these tests.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
function(rovercosim_terrain_test check domain timeout)
  add_test(NAME terrain.${check}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/models_test.py $<TARGET_FILE:rovercosim>
                   ${PROJECT_SOURCE_DIR}/scenarios ${_work}/${check} ${check} ${domain})
  set_tests_properties(terrain.${check} PROPERTIES LABELS "terrain" TIMEOUT ${timeout})
endfunction()
rovercosim_terrain_test(modes-scm 86 400)
rovercosim_terrain_test(modes-table 87 400)
rovercosim_terrain_test(table-reproduces-wr 0 120)
rovercosim_terrain_test(scm-multipass 0 120)
rovercosim_terrain_test(scm-save-load 88 120)
rovercosim_terrain_test(bad-input 0 60)

# The example external terrain as the terrain of a distributed real-time run, the nodes on
# either vendor; and a malformed answer makes the run fail with a clear message.
find_program(ROVERCOSIM_TERRAIN_NODE_JS node)
if(ROVERCOSIM_TERRAIN_NODE_JS)
  foreach(case fastdds:89:good cyclonedds:90:good fastdds:91:malformed)
    string(REPLACE ":" ";" _c ${case})
    list(GET _c 0 _dds)
    list(GET _c 1 _domain)
    list(GET _c 2 _kind)
    add_test(NAME terrain.external.${_kind}.${_dds}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/external_terrain_test.sh $<TARGET_FILE:rovercosim>
                     $<TARGET_FILE:rovercosim_external_terrain> ${PROJECT_SOURCE_DIR}/scenarios
                     ${_work}/external-${_kind}-${_dds} ${_dds} ${_domain} ${_kind})
    set_tests_properties(terrain.external.${_kind}.${_dds} PROPERTIES LABELS "terrain;distributed" TIMEOUT 120
                         PROCESSORS 2)
  endforeach()
else()
  message(STATUS "tests/terrain: node (nodejs) not found, external terrain tests not registered")
endif()

add_executable(external_terrain_law_tests external_terrain_law_test.cpp)
target_link_libraries(external_terrain_law_tests PRIVATE rovercosim::external_terrain_law GTest::gmock GTest::gtest_main
  rovercosim_warnings)
gtest_discover_tests(external_terrain_law_tests TEST_PREFIX "terrain." PROPERTIES LABELS "unit")
