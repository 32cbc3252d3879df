# Example external controller: talks only the public DDS topics, links only the generated
# Fast DDS types (rovercosim::idl_fastdds) - no other project library.
add_executable(rovercosim_external_controller main.cpp)
target_include_directories(rovercosim_external_controller PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(rovercosim_external_controller PRIVATE rovercosim::idl_fastdds rovercosim_warnings)

# The DDS-free logic (control_law.hpp) for unit tests.
add_library(rovercosim_external_controller_logic INTERFACE)
add_library(rovercosim::external_controller_logic ALIAS rovercosim_external_controller_logic)
target_include_directories(rovercosim_external_controller_logic INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
