# Multi-host test bed (label "netns"): every node in its own network namespace, bridged, with
# the environment of docker/compose*.yaml. Needs root (CI has it); each test exits 77 = SKIP
# where namespaces are not permitted. DDS domain ids 68..78 belong to these tests; every test
# builds its own isolated network (bridge in a namespace of its own), so tests run in parallel.
find_program(ROVERCOSIM_NETNS_NODE_JS node)
if(NOT ROVERCOSIM_NETNS_NODE_JS)
  message(STATUS "tests/netns: node (nodejs) not found, tests not registered")
  return()
endif()

rovercosim_script_test_paths()

# rovercosim_netns_test(NAME DOMAIN SCRIPT ARGS...)
function(rovercosim_netns_test name domain script)
  add_test(NAME netns.${name} COMMAND bash ${_d}/${script} ${_exe} ${_scen} ${_work}/${name} ${domain} ${ARGN})
  set_tests_properties(netns.${name} PROPERTIES LABELS "netns" TIMEOUT 150 SKIP_RETURN_CODE 77)
endfunction()

# Discovery variants: the run equals the single-namespace loopback run bit for bit.
rovercosim_netns_test(multicast.fastdds 68 netns_test.sh fastdds multicast)
rovercosim_netns_test(multicast.cyclonedds 69 netns_test.sh cyclonedds multicast)
rovercosim_netns_test(multicast.mixed 70 netns_test.sh mixed multicast)
rovercosim_netns_test(discovery_server.fastdds 71 netns_test.sh fastdds discovery)
rovercosim_netns_test(unicast_peers.cyclonedds 72 netns_test.sh cyclonedds discovery)
# Packet loss (5 % and 20 %): nftables on every namespace's output, and the vendors' own loss
# injection; still equal bit for bit, slowdown printed.
rovercosim_netns_test(loss_nft.fastdds 73 netns_test.sh fastdds multicast nft 5 20)
rovercosim_netns_test(loss_nft.cyclonedds 74 netns_test.sh cyclonedds multicast nft 5 20)
rovercosim_netns_test(loss_vendor.fastdds 75 netns_test.sh fastdds multicast vendor 5 20)
rovercosim_netns_test(loss_vendor.cyclonedds 76 netns_test.sh cyclonedds multicast vendor 5 20)
# The bed removes every namespace and process when it is stopped mid-run.
rovercosim_netns_test(cleanup_on_sigterm 77 cleanup_test.sh)
# The Fast DDS loss-injection variables themselves (no root needed).
add_test(NAME netns.fastdds_loss_env COMMAND bash ${_d}/loss_env_test.sh ${_exe} ${_scen} ${_work}/loss_env 78)
set_tests_properties(netns.fastdds_loss_env PROPERTIES LABELS "netns" TIMEOUT 60)
# Partitions (issue 18): one node's host cut off mid-run; 0.5 s heals bit for bit, 4 s aborts
# naming it. They share the multicast tests' domain ids, never at the same time (lock: the
# leftover check looks for processes by domain id).
rovercosim_netns_test(partition.fastdds 68 partition_test.sh fastdds terrain)
rovercosim_netns_test(partition.cyclonedds 69 partition_test.sh cyclonedds plant)
rovercosim_netns_test(partition.mixed 70 partition_test.sh mixed controller)
set_tests_properties(netns.multicast.fastdds netns.partition.fastdds PROPERTIES RESOURCE_LOCK rovercosim_dds_domain_68)
set_tests_properties(netns.multicast.cyclonedds netns.partition.cyclonedds PROPERTIES RESOURCE_LOCK rovercosim_dds_domain_69)
set_tests_properties(netns.multicast.mixed netns.partition.mixed PROPERTIES RESOURCE_LOCK rovercosim_dds_domain_70)
