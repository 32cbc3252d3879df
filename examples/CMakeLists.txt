# Example programs that play a role of a run from outside, on the public DDS topics only.

# rovercosim_example(NAME PART): the program rovercosim_NAME from main.cpp of the calling folder,
# linked to the generated Fast DDS types only (rovercosim::idl_fastdds, no other project
# library), and rovercosim::NAME_PART, the folder's DDS-free headers for unit tests.
function(rovercosim_example name part)
  add_executable(rovercosim_${name} main.cpp)
  target_include_directories(rovercosim_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  target_link_libraries(rovercosim_${name} PRIVATE rovercosim::idl_fastdds rovercosim_warnings)
  add_library(rovercosim_${name}_${part} INTERFACE)
  add_library(rovercosim::${name}_${part} ALIAS rovercosim_${name}_${part})
  target_include_directories(rovercosim_${name}_${part} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

add_subdirectory(external_controller)
add_subdirectory(external_terrain)
