# Example external controller: plays the controller over the public DDS topics (main.cpp);
# its DDS-free logic (control_law.hpp) is rovercosim::external_controller_logic for unit tests.
rovercosim_example(external_controller logic)
