# The Docker image and the compose files, run for real with podman (label "containers";
# containers_test.sh). Needs root, podman, podman-compose, runc and debootstrap (scripts/test.sh
# installs them); each test exits 77 = SKIP where podman cannot run.
#
# containers.image builds the image (a full project build in a container) and runs alone: a
# build beside the timing-sensitive tests would load both cores for minutes. The compose runs
# share one podman store, so they take turns (RESOURCE_LOCK). Each runs in a network namespace
# of its own; DDS domain ids 101-104 are theirs.
set(_d ${CMAKE_CURRENT_SOURCE_DIR})
set(_script ${_d}/containers_test.sh)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_exe $<TARGET_FILE:rovercosim>)
set(_scen ${PROJECT_SOURCE_DIR}/scenarios)

add_test(NAME containers.image COMMAND bash ${_script} image ${PROJECT_SOURCE_DIR})
set_tests_properties(containers.image PROPERTIES LABELS "containers" TIMEOUT 1500 SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE FIXTURES_SETUP rovercosim_image RESOURCE_LOCK rovercosim_podman)

# rovercosim_container_test(NAME WHAT DOMAIN COMPOSE_FILE DDS [UID:GID])
function(rovercosim_container_test name what domain file dds)
  add_test(NAME containers.${name}
           COMMAND bash ${_script} ${what} ${PROJECT_SOURCE_DIR} ${_exe} ${_scen} ${_work} ${domain} ${file} ${dds} ${ARGN})
  set_tests_properties(containers.${name} PROPERTIES LABELS "containers" TIMEOUT 400 SKIP_RETURN_CODE 77
    FIXTURES_REQUIRED rovercosim_image RESOURCE_LOCK rovercosim_podman)
endfunction()

rovercosim_container_test(compose.multicast.fastdds compose 101 compose.yaml fastdds)
rovercosim_container_test(compose.discovery.fastdds compose 102 compose.discovery.yaml fastdds)
# As a user of one's own (nobody): the recording in the bind mount is theirs, not root's.
rovercosim_container_test(compose.discovery.cyclonedds compose 103 compose.discovery.yaml cyclonedds 65534:65534)
rovercosim_container_test(kill.terrain kill 104 compose.yaml cyclonedds)

add_test(NAME containers.clean COMMAND bash ${_script} clean ${PROJECT_SOURCE_DIR})
set_tests_properties(containers.clean PROPERTIES LABELS "containers" TIMEOUT 120 SKIP_RETURN_CODE 77
  FIXTURES_CLEANUP rovercosim_image RESOURCE_LOCK rovercosim_podman)
