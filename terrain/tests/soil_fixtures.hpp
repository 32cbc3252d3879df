// What the soil-model tests share: soil A under the study's wheel, a wheel at rest.
#pragma once

#include "rovercosim/terrain/make_soil_model.hpp"

namespace rovercosim::terrain::fixtures {

inline TerrainParams soilA() {
  TerrainParams p;
  p.soil = builtinSoil("A");
  p.wheel = {0.175, 0.15};
  return p;
}

inline WheelState resting(double sinkage_m) {
  WheelState w;
  w.sinkage_m = sinkage_m;
  return w;
}

}  // namespace rovercosim::terrain::fixtures
