# Example external terrain: plays the terrain role over the public DDS topics, links only the
# generated Fast DDS types (rovercosim::idl_fastdds) - no other project library.
add_executable(rovercosim_external_terrain main.cpp)
target_include_directories(rovercosim_external_terrain PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(rovercosim_external_terrain PRIVATE rovercosim::idl_fastdds rovercosim_warnings)

# The DDS-free soil law (soil_law.hpp) for unit tests.
add_library(rovercosim_external_terrain_law INTERFACE)
add_library(rovercosim::external_terrain_law ALIAS rovercosim_external_terrain_law)
target_include_directories(rovercosim_external_terrain_law INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
