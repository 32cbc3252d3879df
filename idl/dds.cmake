# DDS topic types generated at build time from rovercosim.idl, one library per vendor.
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

set(_rovercosim_idl ${CMAKE_CURRENT_SOURCE_DIR}/rovercosim.idl)
set(_rovercosim_gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)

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
add_library(rovercosim_idl_fastdds STATIC ${_fast_outputs})
add_library(rovercosim::idl_fastdds ALIAS rovercosim_idl_fastdds)
target_include_directories(rovercosim_idl_fastdds SYSTEM PUBLIC ${_rovercosim_gen_root}/fastdds)
target_link_libraries(rovercosim_idl_fastdds PUBLIC fastrtps fastcdr)
set_target_properties(rovercosim_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)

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
add_library(rovercosim_idl_cyclonedds STATIC ${_cyc_outputs})
add_library(rovercosim::idl_cyclonedds ALIAS rovercosim_idl_cyclonedds)
target_include_directories(rovercosim_idl_cyclonedds SYSTEM PUBLIC ${_rovercosim_gen_root}/cyclonedds)
target_link_libraries(rovercosim_idl_cyclonedds PUBLIC CycloneDDS::ddsc)
set_target_properties(rovercosim_idl_cyclonedds PROPERTIES POSITION_INDEPENDENT_CODE ON)
