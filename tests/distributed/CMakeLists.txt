# Multi-process tests of the distributed shell (label "distributed"). Every test has its own
# DDS domain ids (41..52, 92 and 98..100 here; the suite's fixed ids are 41..92, below 102 so their ports stay out of
# the kernel's ephemeral range; automatic picks, with lock files, are 1..40: transport/domain_id.hpp).
find_program(ROVERCOSIM_NODE_JS node)
add_executable(distributed_rogue_writer rogue_writer.cpp)
target_link_libraries(distributed_rogue_writer PRIVATE rovercosim::transport rovercosim_warnings)

if(NOT ROVERCOSIM_NODE_JS)
  message(STATUS "tests/distributed: node (nodejs) not found, tests not registered")
  return()
endif()

rovercosim_script_test_paths()
function(rovercosim_distributed_test name)
  add_test(NAME distributed.${name} COMMAND bash ${ARGN})
  set_tests_properties(distributed.${name} PROPERTIES LABELS "distributed" TIMEOUT 120)
endfunction()

set(_domain 41)
foreach(dds fastdds cyclonedds mixed)
  rovercosim_distributed_test(equal.${dds} ${_d}/equal_test.sh ${_exe} ${_scen} ${_work}/equal-${dds} ${dds} ${_domain})
  math(EXPR _domain "${_domain} + 1")
endforeach()
# Outside readers (issue 18): a reader of every topic, a slow one, a stopped one beside a
# real-time run. They share the equal tests' domain ids, one test at a time on each (lock).
# Mixed: the readers alternate vendors (a Fast DDS reader of every topic, a slow Cyclone DDS
# one, a stopped Fast DDS one). They compare wall times of runs made one after the other, so
# nothing else of the suite runs beside them (RUN_SERIAL): with another test's five processes
# starting or ending between two runs, the runs without a reader differed by 10 % by themselves
# under two CPU hogs (stress round, 2026-12-24: 4.13 and 4.55 s, a reader's run 1.205 x).
set(_domain 41)
foreach(dds fastdds cyclonedds mixed)
  rovercosim_distributed_test(outside_readers.${dds} ${_d}/outside_readers_test.sh ${_exe} ${_scen}
    ${_work}/outside-${dds} $<TARGET_FILE:security_intruder> ${dds} ${_domain})
  set_tests_properties(distributed.equal.${dds} distributed.outside_readers.${dds}
    PROPERTIES RESOURCE_LOCK rovercosim_dds_domain_${_domain})
  set_tests_properties(distributed.outside_readers.${dds} PROPERTIES RUN_SERIAL TRUE)
  math(EXPR _domain "${_domain} + 1")
endforeach()
set(_kill_vendors fastdds cyclonedds mixed fastdds cyclonedds)
set(_i 0)
foreach(role plant terrain controller logger coordinator)
  list(GET _kill_vendors ${_i} dds)
  rovercosim_distributed_test(kill.${role} ${_d}/kill_test.sh ${_exe} ${_scen} ${_work}/kill-${role} ${dds} ${_domain} ${role})
  math(EXPR _domain "${_domain} + 1")
  math(EXPR _i "${_i} + 1")
endforeach()
rovercosim_distributed_test(order_and_parallel ${_d}/order_test.sh ${_exe} ${_scen} ${_work}/order 49 50)
rovercosim_distributed_test(rogue_samples ${_d}/rogue_test.sh ${_exe} ${_scen} ${_work}/rogue
  $<TARGET_FILE:distributed_rogue_writer> mixed 51)
rovercosim_distributed_test(realtime_slow_controller ${_d}/realtime_test.sh ${_exe} ${_scen} ${_work}/realtime cyclonedds 52)
rovercosim_distributed_test(rejoin ${_d}/rejoin_test.sh ${_exe} ${_scen} ${_work}/rejoin fastdds 92)

# `rovercosim monitor` (label "monitor" too): a run of each vendor watched to completion (a
# Fast DDS monitor on the Cyclone DDS run), and a mixed run aborted by killing the terrain while
# a second monitor watches domain 99, where no run is: the lock keeps monitor.complete.cyclonedds
# (its run is on 99) from running at the same time.
function(rovercosim_monitor_test name)
  add_test(NAME distributed.monitor.${name} COMMAND bash ${_d}/monitor_test.sh ${_exe} ${_scen} ${_work}/monitor-${name} ${ARGN})
  set_tests_properties(distributed.monitor.${name} PROPERTIES LABELS "monitor;distributed" TIMEOUT 120)
endfunction()
rovercosim_monitor_test(complete.fastdds complete fastdds fastdds 98)
rovercosim_monitor_test(complete.cyclonedds complete cyclonedds fastdds 99)
rovercosim_monitor_test(abort.mixed abort mixed cyclonedds 100 99)
set_tests_properties(distributed.monitor.complete.cyclonedds distributed.monitor.abort.mixed
  PROPERTIES RESOURCE_LOCK rovercosim_dds_domain_99)
