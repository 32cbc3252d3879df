# DDS Security tests (issue 8, item 6; label "security", domain ids 79..81): secure runs on
# Fast DDS and Cyclone DDS with credentials from security/make_pki.sh; intruders without
# credentials or with another CA's certificate receive nothing; a plain run is the control;
# an observer identity (read NodeStatus only) cannot publish into a run (issue 18).
# Mixed vendors under security work with these settings (docs/security.md): tested too.
add_executable(security_intruder intruder.cpp)
target_link_libraries(security_intruder PRIVATE rovercosim::transport rovercosim_warnings)
add_executable(security_injector injector.cpp)
target_link_libraries(security_injector PRIVATE rovercosim::transport rovercosim_warnings)

find_program(ROVERCOSIM_NODE_JS node)
find_program(ROVERCOSIM_OPENSSL openssl)
if(NOT ROVERCOSIM_NODE_JS OR NOT ROVERCOSIM_OPENSSL)
  message(STATUS "tests/security: node (nodejs) or openssl not found, tests not registered")
  return()
endif()

set(_domain 79)
foreach(dds fastdds cyclonedds mixed)
  add_test(NAME security.${dds}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/secure_test.sh $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}/scenarios
            ${CMAKE_CURRENT_BINARY_DIR}/work/${dds} $<TARGET_FILE:security_intruder>
            ${PROJECT_SOURCE_DIR}/security/make_pki.sh ${dds} ${_domain})
  set_tests_properties(security.${dds} PROPERTIES LABELS "security" TIMEOUT 300)
  # Least privilege: an observer identity cannot publish into a run. Shares the domain id of
  # security.${dds}, never at the same time (lock).
  add_test(NAME security.privilege.${dds}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/privilege_test.sh $<TARGET_FILE:rovercosim> ${PROJECT_SOURCE_DIR}/scenarios
            ${CMAKE_CURRENT_BINARY_DIR}/work/privilege-${dds} $<TARGET_FILE:security_injector>
            ${PROJECT_SOURCE_DIR}/security/make_pki.sh ${dds} ${_domain})
  set_tests_properties(security.privilege.${dds} PROPERTIES LABELS "security" TIMEOUT 300)
  set_tests_properties(security.${dds} security.privilege.${dds} PROPERTIES RESOURCE_LOCK rovercosim_dds_domain_${_domain})
  math(EXPR _domain "${_domain} + 1")
endforeach()
