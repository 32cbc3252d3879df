# Example programs that play a role of a run from outside, on the public DDS topics only.
add_subdirectory(external_controller)
add_subdirectory(external_terrain)
