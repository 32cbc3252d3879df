# Example external terrain: plays the terrain over the public DDS topics (main.cpp); its soil
# law (soil_law.hpp) is rovercosim::external_terrain_law for unit tests.
rovercosim_example(external_terrain law)
