# DDS topic types generated at build time from rovercosim.idl (itself printed from the field
# lists), one library per vendor.
# Output goes to the build tree only. Headers are reachable as
#   <rovercosim/idl/fastdds/rovercosim.h>, <rovercosim/idl/fastdds/rovercosimPubSubTypes.h>
#   <rovercosim/idl/cyclonedds/rovercosim.h>
# (distinct folders because both generators name their output rovercosim.h).
# Generated code is compiled without the project's warning flags (rovercosim_warnings is not linked).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)

find_program(ROVERCOSIM_FASTDDSGEN fastddsgen REQUIRED)
if(TARGET CycloneDDS::idlc)
  set(ROVERCOSIM_IDLC CycloneDDS::idlc)
else()
  find_program(ROVERCOSIM_IDLC idlc REQUIRED)
endif()

set(_rovercosim_gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
# rovercosim.idl itself is printed from the field lists of messages/ (rovercosim_schema).
set(_rovercosim_idl ${_rovercosim_gen_root}/rovercosim.idl)
file(MAKE_DIRECTORY ${_rovercosim_gen_root})
add_custom_command(
  OUTPUT ${_rovercosim_idl}
  COMMAND rovercosim_schema idl ${_rovercosim_idl}
  DEPENDS rovercosim_schema
  COMMENT "rovercosim.idl from the field lists"
  VERBATIM)
# What an external component builds against (examples/, docs/terrain.md): installed beside the data.
install(FILES ${_rovercosim_idl} DESTINATION ${ROVERCOSIM_INSTALL_DATADIR}/idl)

# rovercosim_idl_library(VENDOR SOURCES generated... LINK libraries...): the generated types of
# one vendor as rovercosim::idl_VENDOR, headers under <rovercosim/idl/VENDOR/...>.
function(rovercosim_idl_library vendor)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_library(rovercosim_idl_${vendor} STATIC ${ARG_SOURCES})
  add_library(rovercosim::idl_${vendor} ALIAS rovercosim_idl_${vendor})
  target_include_directories(rovercosim_idl_${vendor} SYSTEM PUBLIC ${_rovercosim_gen_root}/${vendor})
  target_link_libraries(rovercosim_idl_${vendor} PUBLIC ${ARG_LINK})
  set_target_properties(rovercosim_idl_${vendor} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# --- Fast DDS (fastddsgen 2.3: .h/.cxx + PubSubTypes; no -typeobject so the type is matched by
# name only, which is what Cyclone DDS interoperability needs).
set(_fast_dir ${_rovercosim_gen_root}/fastdds/rovercosim/idl/fastdds)
file(MAKE_DIRECTORY ${_fast_dir})  # also the generator's working directory
set(_fast_outputs
  ${_fast_dir}/rovercosim.h ${_fast_dir}/rovercosim.cxx
  ${_fast_dir}/rovercosimPubSubTypes.h ${_fast_dir}/rovercosimPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${_fast_outputs}
  COMMAND ${ROVERCOSIM_FASTDDSGEN} -replace -d ${_fast_dir} ${_rovercosim_idl}
  DEPENDS ${_rovercosim_idl}
  WORKING_DIRECTORY ${_fast_dir}
  COMMENT "fastddsgen rovercosim.idl"
  VERBATIM)
rovercosim_idl_library(fastdds SOURCES ${_fast_outputs} LINK fastrtps fastcdr)

# --- Cyclone DDS (idlc C generator: rovercosim.c/.h with topic descriptors).
set(_cyc_dir ${_rovercosim_gen_root}/cyclonedds/rovercosim/idl/cyclonedds)
file(MAKE_DIRECTORY ${_cyc_dir})
set(_cyc_outputs ${_cyc_dir}/rovercosim.h ${_cyc_dir}/rovercosim.c)
add_custom_command(
  OUTPUT ${_cyc_outputs}
  COMMAND ${ROVERCOSIM_IDLC} -o ${_cyc_dir} ${_rovercosim_idl}
  DEPENDS ${_rovercosim_idl}
  COMMENT "idlc rovercosim.idl"
  VERBATIM)
rovercosim_idl_library(cyclonedds SOURCES ${_cyc_outputs} LINK CycloneDDS::ddsc)
