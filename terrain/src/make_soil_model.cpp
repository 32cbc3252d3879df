#include "rovercosim/terrain/make_soil_model.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace rovercosim::terrain {

void SoilModel::loadSoil(std::string_view) {
  throw std::invalid_argument("terrain.model = \"" + std::string(name()) + "\" keeps no soil state to load");
}

SoilModelKind soilModelKind(std::string_view name) {
  std::string allowed;
  for (const auto& [k, n] : kSoilModelNames) {
    if (n == name) return k;
    allowed += (allowed.empty() ? "" : ", ") + std::string(n);
  }
  throw std::invalid_argument("terrain.model = \"" + std::string(name) + "\", allowed: " + allowed);
}

std::unique_ptr<SoilModel> makeSoilModel(const SoilModelConfig& c) {
  switch (c.kind) {
    case SoilModelKind::kWongReece: return std::make_unique<WongReeceModel>(c.terrain);
    case SoilModelKind::kScm:
      return std::make_unique<ScmModel>(c.terrain.soil, c.terrain.wheel, c.scm, c.terrain.slip_velocity_floor_m_s, c.dt_s);
    case SoilModelKind::kTable: return std::make_unique<TableModel>(c.table, c.terrain);
  }
  throw std::invalid_argument("makeSoilModel: unknown model");
}

}  // namespace rovercosim::terrain
