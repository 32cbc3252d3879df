// Choosing a soil model: the three built-in models behind the SoilModel interface.
#pragma once

#include <memory>
#include <string_view>

#include "rovercosim/terrain/scm_model.hpp"
#include "rovercosim/terrain/soil_model.hpp"
#include "rovercosim/terrain/table_model.hpp"
#include "rovercosim/terrain/wong_reece_model.hpp"

namespace rovercosim::terrain {

/// Everything a model needs: which one, the common terrain parameters (soil, wheel, contact,
/// multipass, slip floor), the model's own, and the step.
struct SoilModelConfig {
  SoilModelKind kind = SoilModelKind::kWongReece;
  TerrainParams terrain;
  ScmParams scm;
  TableModelParams table;  ///< kTable only
  double dt_s = 0.001;
};

/// A new model with fresh soil. Throws std::invalid_argument naming a bad parameter.
std::unique_ptr<SoilModel> makeSoilModel(const SoilModelConfig& config);

}  // namespace rovercosim::terrain
